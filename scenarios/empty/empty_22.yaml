# dgap scenario; format in scenarios/README.md
name: empty_22
world: ../../worlds/empty.yaml
seed: 17533906277824890361
timeout: 300
robot:
  start: [1.65, 17.27]
  start_yaw: 0
  goal: [26.92, 14.28]
agents:
  - waypoints: [[15.24, 10.78], [12.59, 4.7]]
  - waypoints: [[8.66, 10.36], [18.74, 3.12]]
  - waypoints: [[27.69, 15.79], [11.88, 12.78]]
  - waypoints: [[17.08, 14.85], [4.35, 23.04]]
  - waypoints: [[21.9, 4.5], [15.56, 4.84]]
  - waypoints: [[7.61, 18.8], [3.48, 3.88]]
  - waypoints: [[30.06, 20.92], [3.54, 9.1]]
  - waypoints: [[15.65, 12.24], [15.26, 5.76]]
  - waypoints: [[21.31, 21.48], [26.87, 9.63]]
  - waypoints: [[12.48, 22.62], [18.3, 2.44]]
  - waypoints: [[6.31, 8.65], [29.64, 8.19]]
  - waypoints: [[17.3, 5.27], [11.34, 6.28]]
  - waypoints: [[18.9, 21.35], [11.38, 21.8]]
  - waypoints: [[11.36, 17.25], [23.35, 20.94]]
  - waypoints: [[2.74, 1.49], [24.28, 13.46]]
