# dgap scenario; format in scenarios/README.md
name: empty_20
world: ../../worlds/empty.yaml
seed: 18050593002683079936
timeout: 300
robot:
  start: [29.25, 22.82]
  start_yaw: 0
  goal: [1.5, 1.46]
agents:
  - waypoints: [[25.84, 2.66], [3, 18.88]]
  - waypoints: [[22.1, 2.65], [30.18, 17.64]]
  - waypoints: [[26.68, 22.65], [16.35, 10.55]]
  - waypoints: [[22.22, 17.48], [23.24, 2.95]]
  - waypoints: [[8.01, 7.56], [26.28, 3.32]]
  - waypoints: [[26.55, 16.08], [19.87, 17.37]]
  - waypoints: [[4.61, 18.26], [9.68, 22.66]]
  - waypoints: [[27.64, 1.12], [5.01, 14.6]]
  - waypoints: [[17.07, 19.43], [15.07, 3.2]]
  - waypoints: [[21.59, 18.64], [28.34, 17.48]]
  - waypoints: [[4.54, 20.12], [13.03, 14.8]]
  - waypoints: [[24.99, 20.21], [24.13, 17.52]]
  - waypoints: [[5.76, 14.52], [4.46, 5.57]]
  - waypoints: [[1.26, 2.12], [26.33, 16.47]]
  - waypoints: [[22.93, 1.93], [21.71, 16.69]]
