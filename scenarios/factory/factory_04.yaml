# dgap scenario; format in scenarios/README.md
name: factory_04
world: ../../worlds/factory.yaml
seed: 8100209503295373697
timeout: 300
robot:
  start: [26.14, 0.67]
  start_yaw: 0
  goal: [-4.33, 5.03]
agents:
  - waypoints: [[11.47, -5.25], [10.57, -3.05]]
  - waypoints: [[6.3, -3.59], [11.58, 5.22]]
  - waypoints: [[9.04, 3.51], [12.79, 2.22]]
  - waypoints: [[23.91, 4.4], [20.71, 5.17]]
  - waypoints: [[20.24, 3.96], [25.2, 5.15]]
  - waypoints: [[-5.56, 5.43], [-0.96, 2.71]]
  - waypoints: [[23.85, 5.51], [10.28, 2.46]]
  - waypoints: [[1.43, 3.56], [14.33, 4.51]]
  - waypoints: [[1.2, -5.49], [-1.81, -4.02]]
  - waypoints: [[27.56, -5.2], [27.78, -7.56]]
  - waypoints: [[7.95, 0.58], [12.39, 3.78]]
  - waypoints: [[25.32, 6.23], [29.12, 3.41]]
  - waypoints: [[-3.45, -5.59], [-0.29, -4.83]]
  - waypoints: [[8.8, -1.5], [15.45, 3.96]]
  - waypoints: [[9.05, -3.31], [6.81, 5.98]]
