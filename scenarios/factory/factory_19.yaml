# dgap scenario; format in scenarios/README.md
name: factory_19
world: ../../worlds/factory.yaml
seed: 10071515145290247935
timeout: 300
robot:
  start: [28.34, 10.21]
  start_yaw: 0
  goal: [-9.27, 9.01]
agents:
  - waypoints: [[21.43, 7.87], [27.85, 9.12]]
  - waypoints: [[2.4, 9.06], [-1.55, 10.15]]
  - waypoints: [[21.58, 10.26], [29.52, 8.29]]
  - waypoints: [[-3.41, -6.42], [-2.62, -8.67]]
  - waypoints: [[5.02, 9.56], [-4.69, 9.87]]
  - waypoints: [[5.21, 10.46], [-2.95, 9.04]]
  - waypoints: [[-0.18, 10.19], [8.94, 10.21]]
  - waypoints: [[22.06, 8.7], [25.41, 8.33]]
  - waypoints: [[-0.03, 8.8], [5.84, 10.43]]
  - waypoints: [[-3.47, 8.51], [9.47, 9.52]]
  - waypoints: [[-6.75, 9.05], [-0.53, 8.75]]
  - waypoints: [[-2.02, 9.14], [4.21, 8.71]]
  - waypoints: [[4.01, 10.16], [-1.1, 9.51]]
  - waypoints: [[3.9, 9.08], [0.95, 9.91]]
  - waypoints: [[-5.41, -9.34], [-6.02, -6.9]]
