# dgap scenario; format in scenarios/README.md
name: empty_03
world: ../../worlds/empty.yaml
seed: 4454391740435665690
timeout: 300
robot:
  start: [5.71, 8.23]
  start_yaw: 0
  goal: [29.66, 14.56]
agents:
  - waypoints: [[9.78, 17.08], [19.36, 20.72]]
  - waypoints: [[8.91, 15.62], [17.03, 18.49]]
  - waypoints: [[23.29, 20.35], [24.3, 13.62]]
  - waypoints: [[11.92, 11.68], [2.73, 6.96]]
  - waypoints: [[9.49, 20.13], [26.8, 2.78]]
  - waypoints: [[23.86, 12.39], [6.62, 6.3]]
  - waypoints: [[18.28, 19.77], [27.04, 8.1]]
  - waypoints: [[25.97, 3.05], [12.69, 3.18]]
  - waypoints: [[4.94, 10.98], [7.66, 20.15]]
  - waypoints: [[3.55, 6.88], [23.52, 15.78]]
  - waypoints: [[3.47, 8.09], [14.76, 4.14]]
  - waypoints: [[16.94, 23.04], [25.66, 16.14]]
  - waypoints: [[10.01, 15.86], [5.29, 14.59]]
  - waypoints: [[17.84, 17.57], [2.72, 12.36]]
  - waypoints: [[27.11, 7.92], [1.49, 2.12]]
