# dgap scenario; format in scenarios/README.md
name: factory_11
world: ../../worlds/factory.yaml
seed: 17860765233528978572
timeout: 300
robot:
  start: [27.9, 1.51]
  start_yaw: 0
  goal: [-0.22, 2.5]
agents:
  - waypoints: [[8.7, 3.85], [2.4, 4.42]]
  - waypoints: [[15.55, 0.92], [28.83, 0.55]]
  - waypoints: [[19.19, 0.56], [9.94, 0.78]]
  - waypoints: [[12.21, 1.3], [23.83, 0.31]]
  - waypoints: [[10.78, -3.74], [8.44, -0.01]]
  - waypoints: [[11.39, 4.49], [15.82, 5.71]]
  - waypoints: [[-7.27, 0.46], [5.84, -0.1]]
  - waypoints: [[21.65, 0.19], [19.43, 0.53]]
  - waypoints: [[17.56, -5.49], [13.45, -6.35]]
  - waypoints: [[17.54, -2.72], [23.06, -4.32]]
  - waypoints: [[10.03, 3.18], [5.09, -4.02]]
  - waypoints: [[22.97, -4.19], [17.53, -1.9]]
  - waypoints: [[20.08, -4.28], [23.93, -1.94]]
  - waypoints: [[22.9, 5.92], [21.43, 3.97]]
  - waypoints: [[5.28, 4.69], [1.01, 3.94]]
