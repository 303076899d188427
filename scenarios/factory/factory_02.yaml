# dgap scenario; format in scenarios/README.md
name: factory_02
world: ../../worlds/factory.yaml
seed: 16203691694136904382
timeout: 300
robot:
  start: [-7.11, -4.03]
  start_yaw: 0
  goal: [17.68, -2.7]
agents:
  - waypoints: [[14.58, 2.13], [15.04, 5.44]]
  - waypoints: [[5.99, -1.94], [7.84, -0.29]]
  - waypoints: [[19.71, 0.97], [11.84, 1.07]]
  - waypoints: [[11.24, -4.66], [11.35, 2.2]]
  - waypoints: [[9.44, 6.45], [18.95, 2.94]]
  - waypoints: [[11, 5.53], [11.53, -4.47]]
  - waypoints: [[5.23, -4.58], [10, -0.25]]
  - waypoints: [[7.82, 2.94], [13.38, 4.94]]
  - waypoints: [[13.89, 2.29], [7.08, -2.33]]
  - waypoints: [[-1.42, -4.17], [-3.3, -5.43]]
  - waypoints: [[12.42, 0.32], [9.64, 0.09]]
  - waypoints: [[23.2, 0.16], [7.84, 0.46]]
  - waypoints: [[24.26, 5.98], [25.61, 4.44]]
  - waypoints: [[18.78, 3.1], [10.62, 5.47]]
  - waypoints: [[11.03, -5.68], [11.92, 5.64]]
