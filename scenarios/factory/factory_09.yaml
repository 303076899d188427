# dgap scenario; format in scenarios/README.md
name: factory_09
world: ../../worlds/factory.yaml
seed: 13206258595563752560
timeout: 300
robot:
  start: [13.38, 4.49]
  start_yaw: 0
  goal: [28.88, -7.75]
agents:
  - waypoints: [[9.86, 1.64], [13.17, 2.99]]
  - waypoints: [[26.55, -3.91], [17.86, -4.35]]
  - waypoints: [[8, 1.96], [6.98, -3.17]]
  - waypoints: [[23.33, 4.15], [25.83, 3.62]]
  - waypoints: [[11.21, -7.63], [9.28, 2.62]]
  - waypoints: [[23.58, 0.83], [6.8, 0.15]]
  - waypoints: [[6.47, 0], [12.41, 0.39]]
  - waypoints: [[20.7, 5.12], [27.77, 5.27]]
  - waypoints: [[21.32, 3.95], [13.12, 3.59]]
  - waypoints: [[-6.25, -1.4], [-5.49, -3.57]]
  - waypoints: [[0.51, 0.16], [-6.12, -0.42]]
  - waypoints: [[24.13, 4.21], [29.24, 2.93]]
  - waypoints: [[8.93, 2.66], [7.55, 5.36]]
  - waypoints: [[-4.77, -5.5], [-7.76, -2.52]]
  - waypoints: [[8.01, 0.64], [6.85, -1.25]]
