# dgap scenario; format in scenarios/README.md
name: factory_18
world: ../../worlds/factory.yaml
seed: 9459264389105574654
timeout: 300
robot:
  start: [-8.38, -0.76]
  start_yaw: 0
  goal: [28.2, -3.72]
agents:
  - waypoints: [[23.97, 3.19], [22.87, 5.01]]
  - waypoints: [[10.05, -7.61], [10.54, 3.36]]
  - waypoints: [[8.33, -0.16], [3.21, -0.02]]
  - waypoints: [[29.13, -4.08], [28.5, -6.92]]
  - waypoints: [[9.32, -1.26], [12.12, -6.25]]
  - waypoints: [[5.63, -4.29], [11.53, 6.76]]
  - waypoints: [[6.9, 6.58], [5.41, 4.4]]
  - waypoints: [[23.97, 6.59], [18.17, 2.77]]
  - waypoints: [[20.54, 7.27], [18.54, 7.44]]
  - waypoints: [[23.69, -0.79], [19.41, 0.39]]
  - waypoints: [[11.01, 6.46], [13.45, 4.08]]
  - waypoints: [[10.74, 7.42], [9.15, 2.03]]
  - waypoints: [[-1.3, -0.24], [-4.87, 0.46]]
  - waypoints: [[10.14, -0.96], [15.16, 4.81]]
  - waypoints: [[10.07, -2.54], [6.76, -0.95]]
