# dgap scenario; format in scenarios/README.md
name: factory_17
world: ../../worlds/factory.yaml
seed: 4036437470129395734
timeout: 300
robot:
  start: [15.86, 4.86]
  start_yaw: 0
  goal: [-8.55, 6.3]
agents:
  - waypoints: [[19.06, 5.68], [22.27, 6.55]]
  - waypoints: [[28.16, -3.76], [28.38, -6.58]]
  - waypoints: [[10.06, 5.73], [9.3, 1.75]]
  - waypoints: [[-3.04, 4.8], [13.76, 3.19]]
  - waypoints: [[9.46, 4.03], [5.81, -3.89]]
  - waypoints: [[10.19, -4.76], [11.16, -3]]
  - waypoints: [[11.11, 6.47], [6.6, -2.29]]
  - waypoints: [[23.01, -2.75], [22.32, -0.26]]
  - waypoints: [[6.48, -0.73], [0.46, 0.89]]
  - waypoints: [[23.98, 5.56], [28.62, 4.13]]
  - waypoints: [[11.01, 0.42], [28.05, 0.4]]
  - waypoints: [[22.72, 2.93], [25.78, 4.43]]
  - waypoints: [[28.01, 3.8], [20.55, 5.39]]
  - waypoints: [[-7.5, 4.55], [-1.76, 4.02]]
  - waypoints: [[13.08, 1.74], [10.82, -0.15]]
