# dgap scenario; format in scenarios/README.md
name: empty_07
world: ../../worlds/empty.yaml
seed: 16731814596596477950
timeout: 300
robot:
  start: [7.22, 10.88]
  start_yaw: 0
  goal: [28.27, 7.92]
agents:
  - waypoints: [[10.1, 22.81], [29, 22.32]]
  - waypoints: [[25.63, 21.01], [18.07, 17.25]]
  - waypoints: [[23.85, 18.52], [11.59, 8.87]]
  - waypoints: [[23.48, 21.47], [20.37, 8.63]]
  - waypoints: [[13.25, 5.61], [23.59, 5.46]]
  - waypoints: [[21.72, 12.21], [19.67, 10.41]]
  - waypoints: [[3.12, 12.49], [1.24, 2.56]]
  - waypoints: [[13.64, 13.6], [2.78, 14.36]]
  - waypoints: [[4.71, 2.19], [9.36, 21.95]]
  - waypoints: [[8.15, 8.59], [5.91, 18.49]]
  - waypoints: [[12.99, 10.31], [17.12, 13.38]]
  - waypoints: [[21.28, 20.44], [30.48, 5.11]]
  - waypoints: [[30.22, 19.47], [6.31, 17.9]]
  - waypoints: [[15.5, 18.22], [12.88, 6.88]]
  - waypoints: [[3.63, 3.62], [21.31, 15.89]]
