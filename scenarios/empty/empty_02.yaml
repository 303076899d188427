# dgap scenario; format in scenarios/README.md
name: empty_02
world: ../../worlds/empty.yaml
seed: 16203691694136904382
timeout: 300
robot:
  start: [28.14, 4.54]
  start_yaw: 0
  goal: [10.6, 22.1]
agents:
  - waypoints: [[9.55, 7.28], [10.68, 0.97]]
  - waypoints: [[5.15, 1.91], [19.37, 20.98]]
  - waypoints: [[17.12, 5.63], [27.46, 4.37]]
  - waypoints: [[27.79, 22.45], [28.06, 3.78]]
  - waypoints: [[8.07, 11.44], [18.97, 10.38]]
  - waypoints: [[2.11, 10.6], [23, 8.46]]
  - waypoints: [[5.29, 15.6], [19.9, 6.67]]
  - waypoints: [[24.09, 16.51], [25.76, 9.58]]
  - waypoints: [[30.34, 4.34], [18.29, 2.88]]
  - waypoints: [[22.43, 8.44], [5.18, 6.81]]
  - waypoints: [[29.63, 13.08], [14.61, 21.9]]
  - waypoints: [[3.44, 14.74], [9.07, 19.08]]
  - waypoints: [[1.9, 7.01], [8.45, 12.23]]
  - waypoints: [[1.33, 9.55], [30.39, 16.13]]
  - waypoints: [[29.34, 19.01], [4.34, 5.05]]
