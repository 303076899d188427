# dgap scenario; format in scenarios/README.md
name: factory_13
world: ../../worlds/factory.yaml
seed: 7777882645048870392
timeout: 300
robot:
  start: [6.98, -6.26]
  start_yaw: 0
  goal: [-8.51, 5.46]
agents:
  - waypoints: [[14.02, 0.36], [17.33, 0.79]]
  - waypoints: [[15.17, 4.94], [5.19, 3.95]]
  - waypoints: [[11.23, -2], [10.54, -5.1]]
  - waypoints: [[19.79, 6.1], [23.69, 5.85]]
  - waypoints: [[12.57, 4.24], [9.48, 2.35]]
  - waypoints: [[9.93, 2.96], [5.59, -4.35]]
  - waypoints: [[27.5, 4.11], [18.28, 6.68]]
  - waypoints: [[9.7, -0.49], [4.8, -4.21]]
  - waypoints: [[11.43, 6.91], [9.47, 3]]
  - waypoints: [[23.57, -2.92], [21.27, -3.18]]
  - waypoints: [[18.4, 0.5], [14.87, 0.52]]
  - waypoints: [[7.88, -0.23], [10.9, -3.17]]
  - waypoints: [[5.44, 5.16], [1.55, 3.92]]
  - waypoints: [[-0.67, 0.22], [6.26, 0.39]]
  - waypoints: [[12.11, 2.05], [7.46, 4.2]]
