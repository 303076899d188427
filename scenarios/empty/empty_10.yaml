# dgap scenario; format in scenarios/README.md
name: empty_10
world: ../../worlds/empty.yaml
seed: 15078698616355309388
timeout: 300
robot:
  start: [1.34, 1.69]
  start_yaw: 0
  goal: [21.32, 7.56]
agents:
  - waypoints: [[21.89, 17.78], [18.44, 17.95]]
  - waypoints: [[3.39, 5.35], [21.04, 4.57]]
  - waypoints: [[12.28, 3.63], [16.04, 19.84]]
  - waypoints: [[21.34, 2.33], [21.23, 17.58]]
  - waypoints: [[19.73, 20.68], [24.52, 22.01]]
  - waypoints: [[4.75, 7.79], [20.74, 5.1]]
  - waypoints: [[2.87, 6.01], [23.59, 2.28]]
  - waypoints: [[4.64, 9.33], [25.64, 14.59]]
  - waypoints: [[21.72, 22.17], [14.76, 16.81]]
  - waypoints: [[30.45, 12.95], [17.52, 10.06]]
  - waypoints: [[4.39, 13.61], [2.69, 5.39]]
  - waypoints: [[5.28, 8.41], [21.19, 12.28]]
  - waypoints: [[7.56, 9.55], [23.4, 8.57]]
  - waypoints: [[26.81, 18.47], [17.96, 16.88]]
  - waypoints: [[3.67, 18.78], [29.07, 4.79]]
