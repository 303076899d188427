# dgap scenario; format in scenarios/README.md
name: empty_15
world: ../../worlds/empty.yaml
seed: 10356946525688619726
timeout: 300
robot:
  start: [5.96, 1.18]
  start_yaw: 0
  goal: [28.66, 22.57]
agents:
  - waypoints: [[10.67, 7.06], [28.19, 12.19]]
  - waypoints: [[22.95, 22.42], [20.69, 20.31]]
  - waypoints: [[9.74, 16.28], [14.63, 18.39]]
  - waypoints: [[3.22, 1.33], [3.61, 15.18]]
  - waypoints: [[12.01, 7.37], [27.8, 4.24]]
  - waypoints: [[11.2, 20.35], [28.31, 7.59]]
  - waypoints: [[19.7, 14.09], [19.11, 22.87]]
  - waypoints: [[18.87, 13.41], [13.28, 3.86]]
  - waypoints: [[14.13, 8.07], [24.71, 10.16]]
  - waypoints: [[5.79, 14.85], [23.75, 14.34]]
  - waypoints: [[12.76, 19.4], [17.43, 21.28]]
  - waypoints: [[5.7, 6.35], [25.03, 9.1]]
  - waypoints: [[3.33, 16.29], [1.32, 2.58]]
  - waypoints: [[4.49, 5.46], [22.28, 2.28]]
  - waypoints: [[20.33, 14.66], [24.35, 1.68]]
