# dgap scenario; format in scenarios/README.md
name: empty_12
world: ../../worlds/empty.yaml
seed: 4835270760492494889
timeout: 300
robot:
  start: [9.7, 14.43]
  start_yaw: 0
  goal: [27.92, 1.4]
agents:
  - waypoints: [[7.83, 18.56], [9.82, 2.32]]
  - waypoints: [[1.63, 13.92], [12.43, 12.16]]
  - waypoints: [[18.44, 8.66], [2.73, 14.47]]
  - waypoints: [[29.44, 19.96], [21.59, 14.47]]
  - waypoints: [[1.33, 7.28], [20, 19.54]]
  - waypoints: [[12.9, 22.59], [19.43, 11.22]]
  - waypoints: [[11.5, 17.69], [11.24, 15.35]]
  - waypoints: [[4.69, 1.41], [23.66, 19.86]]
  - waypoints: [[3.62, 22.9], [26.09, 21.12]]
  - waypoints: [[4.08, 14.14], [13.41, 2.96]]
  - waypoints: [[22.47, 5.55], [26.95, 11.87]]
  - waypoints: [[12.53, 0.97], [7.74, 12.81]]
  - waypoints: [[28.21, 11.61], [6.3, 12.25]]
  - waypoints: [[17.32, 20.33], [7.97, 2.25]]
  - waypoints: [[23.13, 9.77], [11.88, 7.78]]
