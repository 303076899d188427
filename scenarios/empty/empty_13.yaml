# dgap scenario; format in scenarios/README.md
name: empty_13
world: ../../worlds/empty.yaml
seed: 7777882645048870392
timeout: 300
robot:
  start: [25.79, 4.5]
  start_yaw: 0
  goal: [6.52, 6.92]
agents:
  - waypoints: [[8.2, 5.89], [3.49, 4.06]]
  - waypoints: [[3.51, 13.72], [24.64, 22.38]]
  - waypoints: [[2.81, 3.46], [18.63, 20.51]]
  - waypoints: [[22.08, 10.77], [26.39, 20.33]]
  - waypoints: [[11.59, 5.91], [12.36, 21.26]]
  - waypoints: [[24.91, 21.35], [12.12, 13.23]]
  - waypoints: [[11.49, 13.36], [4.84, 8.28]]
  - waypoints: [[10.54, 3.05], [20.45, 19.45]]
  - waypoints: [[21.34, 18], [15.81, 22.11]]
  - waypoints: [[2.41, 1.27], [14.79, 5.52]]
  - waypoints: [[7.31, 12.78], [13.14, 16.43]]
  - waypoints: [[23, 14.9], [4.06, 18.2]]
  - waypoints: [[22.99, 8.6], [24.48, 10.1]]
  - waypoints: [[20.16, 15.83], [6.85, 16.2]]
  - waypoints: [[22.99, 21.26], [26.84, 7.54]]
