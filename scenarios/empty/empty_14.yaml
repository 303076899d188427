# dgap scenario; format in scenarios/README.md
name: empty_14
world: ../../worlds/empty.yaml
seed: 7537474746931139595
timeout: 300
robot:
  start: [29.39, 4.38]
  start_yaw: 0
  goal: [11.1, 8.54]
agents:
  - waypoints: [[13.95, 10.72], [20.48, 8.29]]
  - waypoints: [[11.66, 7.71], [18.55, 9.8]]
  - waypoints: [[8.91, 1.14], [5.79, 6.82]]
  - waypoints: [[20.75, 10.54], [22.57, 8.09]]
  - waypoints: [[23.51, 15.39], [12.7, 12.16]]
  - waypoints: [[2.97, 8.77], [18.49, 20.09]]
  - waypoints: [[28.39, 21.68], [5.6, 11.55]]
  - waypoints: [[15.92, 21.63], [18.91, 9.26]]
  - waypoints: [[8.01, 19.29], [3.74, 4.12]]
  - waypoints: [[7.2, 20.99], [2, 12.54]]
  - waypoints: [[5.37, 19.06], [21.22, 11.88]]
  - waypoints: [[19.05, 11.79], [24.36, 20.49]]
  - waypoints: [[4.26, 17.66], [11.72, 5.62]]
  - waypoints: [[1.12, 13.52], [16.21, 6.67]]
  - waypoints: [[18.16, 17.57], [3.58, 15.95]]
