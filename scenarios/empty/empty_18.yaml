# dgap scenario; format in scenarios/README.md
name: empty_18
world: ../../worlds/empty.yaml
seed: 9459264389105574654
timeout: 300
robot:
  start: [8.24, 5.09]
  start_yaw: 0
  goal: [17.26, 22.53]
agents:
  - waypoints: [[19.07, 18.59], [26.73, 22.24]]
  - waypoints: [[8.51, 2.58], [19.69, 11.74]]
  - waypoints: [[23.98, 22.49], [29.51, 11.93]]
  - waypoints: [[25.33, 11.45], [13.54, 17.75]]
  - waypoints: [[23.84, 21.78], [20.66, 4.47]]
  - waypoints: [[26.26, 16.28], [17.76, 18.35]]
  - waypoints: [[27, 5.29], [23.04, 19.62]]
  - waypoints: [[14.75, 10.16], [20.04, 5.42]]
  - waypoints: [[7.11, 15.24], [28.9, 7.66]]
  - waypoints: [[16.66, 6.96], [24.42, 6.57]]
  - waypoints: [[23.47, 20.82], [24.83, 3.63]]
  - waypoints: [[14.12, 20.77], [21.91, 9.67]]
  - waypoints: [[29.28, 16.23], [2.49, 4.62]]
  - waypoints: [[30.17, 22.11], [3.91, 21]]
  - waypoints: [[22.4, 17.01], [17.95, 21.05]]
