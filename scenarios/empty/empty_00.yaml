# dgap scenario; format in scenarios/README.md
name: empty_00
world: ../../worlds/empty.yaml
seed: 15418529756718296098
timeout: 300
robot:
  start: [3.84, 6.43]
  start_yaw: 0
  goal: [25.68, 15.97]
agents:
  - waypoints: [[4.66, 20.06], [1, 18.92]]
  - waypoints: [[21.05, 14.3], [23.17, 17.36]]
  - waypoints: [[28.07, 12.77], [29.79, 8.06]]
  - waypoints: [[9.08, 22.05], [9.6, 19.35]]
  - waypoints: [[3.64, 17.5], [17.7, 15.31]]
  - waypoints: [[30.35, 13.28], [7.29, 12.75]]
  - waypoints: [[27.13, 14.11], [9.96, 21.12]]
  - waypoints: [[17.39, 10.16], [7.15, 13.85]]
  - waypoints: [[4.85, 11.17], [26.15, 8.22]]
  - waypoints: [[28.3, 15], [4.36, 16.81]]
  - waypoints: [[10.78, 6.62], [14.72, 15.17]]
  - waypoints: [[11.98, 15.59], [16.1, 15.94]]
  - waypoints: [[8.4, 11.7], [21.86, 6.87]]
  - waypoints: [[5.11, 22.68], [18.9, 22.63]]
  - waypoints: [[9, 5.19], [1.48, 21.28]]
