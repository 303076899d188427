# dgap scenario; format in scenarios/README.md
name: factory_10
world: ../../worlds/factory.yaml
seed: 15078698616355309388
timeout: 300
robot:
  start: [28.85, 5.04]
  start_yaw: 0
  goal: [-1.53, -3.35]
agents:
  - waypoints: [[23.9, 0.16], [28.73, 1.85]]
  - waypoints: [[11.76, 5.18], [7.17, 0.09]]
  - waypoints: [[13.83, 1.1], [11.48, 4.8]]
  - waypoints: [[7.17, 4.08], [10.94, 0.19]]
  - waypoints: [[13.95, 4.73], [5.25, -3.92]]
  - waypoints: [[2.88, 4.02], [3.18, 6.05]]
  - waypoints: [[11, 2.54], [11.84, 5.37]]
  - waypoints: [[7.18, 5.56], [11.69, -4.21]]
  - waypoints: [[9.92, 0.98], [11.96, -7.21]]
  - waypoints: [[7.3, 0.34], [11.51, -2.47]]
  - waypoints: [[1.24, -3.94], [-3.97, -2.84]]
  - waypoints: [[7.75, 3.64], [23.15, 4.7]]
  - waypoints: [[-0.05, -3.04], [-2.06, -2.86]]
  - waypoints: [[11.6, -3.37], [10.63, 2.93]]
  - waypoints: [[9.43, -5.33], [10.07, 5.53]]
