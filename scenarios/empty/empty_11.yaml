# dgap scenario; format in scenarios/README.md
name: empty_11
world: ../../worlds/empty.yaml
seed: 17860765233528978572
timeout: 300
robot:
  start: [29.64, 13.5]
  start_yaw: 0
  goal: [1.52, 14.49]
agents:
  - waypoints: [[19.73, 5.18], [4.72, 17.37]]
  - waypoints: [[19.47, 7.84], [1.19, 21.19]]
  - waypoints: [[21.41, 3.69], [13.67, 4.77]]
  - waypoints: [[4.59, 8.41], [17.82, 7.43]]
  - waypoints: [[24.63, 6.34], [17.42, 12.76]]
  - waypoints: [[12.08, 14.09], [21.55, 7.58]]
  - waypoints: [[9.48, 20.6], [20.31, 7.13]]
  - waypoints: [[28.13, 21.46], [21.79, 6.24]]
  - waypoints: [[24.99, 7.71], [17.42, 13.74]]
  - waypoints: [[5.79, 21.95], [13.11, 9.11]]
  - waypoints: [[12.53, 15.17], [27.46, 11.93]]
  - waypoints: [[5.83, 18], [16.98, 11.67]]
  - waypoints: [[9.43, 16.91], [19.85, 12.81]]
  - waypoints: [[18.57, 10.36], [30.37, 12.38]]
  - waypoints: [[20.85, 8.14], [3.36, 20.48]]
