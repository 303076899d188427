# dgap scenario; format in scenarios/README.md
name: factory_00
world: ../../worlds/factory.yaml
seed: 15418529756718296098
timeout: 300
robot:
  start: [19.49, 8.3]
  start_yaw: 0
  goal: [-7.44, 0.62]
agents:
  - waypoints: [[11.29, -0.5], [6.24, 0.37]]
  - waypoints: [[1.41, -5.83], [0.3, -8.93]]
  - waypoints: [[13.85, 1.72], [7.58, 1.73]]
  - waypoints: [[20.43, 1.38], [22.64, -2.61]]
  - waypoints: [[11.13, -3.72], [7.24, -1.14]]
  - waypoints: [[20.01, 0.23], [8.31, 0.91]]
  - waypoints: [[27.63, 0.6], [25.47, 0.21]]
  - waypoints: [[-0.09, 0.98], [1.03, 3.42]]
  - waypoints: [[12.71, 3.41], [24.88, 5.34]]
  - waypoints: [[25.45, 4.48], [3.86, 3.74]]
  - waypoints: [[7.43, -1.15], [14.2, 2.24]]
  - waypoints: [[27.47, 4.32], [21.02, 5.26]]
  - waypoints: [[10.77, 1.4], [11.14, -1.5]]
  - waypoints: [[14.63, 0.75], [25.41, 0.92]]
  - waypoints: [[23.59, -4.01], [23.25, 0.72]]
