# dgap scenario; format in scenarios/README.md
name: empty_04
world: ../../worlds/empty.yaml
seed: 8100209503295373697
timeout: 300
robot:
  start: [2.73, 1.07]
  start_yaw: 0
  goal: [26.3, 4.82]
agents:
  - waypoints: [[24.89, 15.37], [29.73, 17.55]]
  - waypoints: [[5.39, 7.85], [8.86, 6.12]]
  - waypoints: [[28.24, 12.52], [22.6, 16.78]]
  - waypoints: [[21.81, 1.36], [12.32, 2.13]]
  - waypoints: [[10.64, 5.26], [25.66, 21.45]]
  - waypoints: [[19.61, 4.96], [29.17, 13.14]]
  - waypoints: [[14.3, 11.62], [22.94, 14.93]]
  - waypoints: [[2.23, 16.33], [18.16, 20.35]]
  - waypoints: [[19.45, 21.66], [5.33, 14.25]]
  - waypoints: [[18.95, 22.88], [3.9, 2.1]]
  - waypoints: [[3.51, 17.35], [9.74, 1.71]]
  - waypoints: [[25.52, 9.75], [30.16, 13.03]]
  - waypoints: [[11.3, 1.13], [25.42, 16.01]]
  - waypoints: [[30.35, 18.49], [13.62, 13.15]]
  - waypoints: [[1.89, 10.27], [15.87, 8.62]]
