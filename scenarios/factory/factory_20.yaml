# dgap scenario; format in scenarios/README.md
name: factory_20
world: ../../worlds/factory.yaml
seed: 18050593002683079936
timeout: 300
robot:
  start: [-8.14, -0.47]
  start_yaw: 0
  goal: [29.28, -5.59]
agents:
  - waypoints: [[0.05, -4.64], [3.93, -4.11]]
  - waypoints: [[21.03, 4.67], [18.03, 4.27]]
  - waypoints: [[11.95, 4.24], [9.66, 6.47]]
  - waypoints: [[28.98, 1.88], [25.28, 5.1]]
  - waypoints: [[6.88, -3.63], [9.28, -2.02]]
  - waypoints: [[8.19, 0.32], [12.01, -6.72]]
  - waypoints: [[9.45, -3.99], [8.8, 0.46]]
  - waypoints: [[26.26, 4.86], [23.66, 5.57]]
  - waypoints: [[16.16, -2.95], [16.59, -0.07]]
  - waypoints: [[25.15, 5.28], [18.93, 7.26]]
  - waypoints: [[11.67, -7], [9.93, -8.06]]
  - waypoints: [[13.24, 1.93], [10.56, 5.14]]
  - waypoints: [[19.23, 7.34], [19.53, 4.39]]
  - waypoints: [[28.76, 2.57], [26.29, 4.06]]
  - waypoints: [[18.51, 0.69], [12.87, 1.12]]
