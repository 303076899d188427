# dgap scenario; format in scenarios/README.md
name: factory_23
world: ../../worlds/factory.yaml
seed: 1821456681258822550
timeout: 300
robot:
  start: [-3.92, 5.28]
  start_yaw: 0
  goal: [21.33, 3.48]
agents:
  - waypoints: [[21.78, 3.38], [26.6, 4.68]]
  - waypoints: [[15.96, -1.82], [23.67, -2.87]]
  - waypoints: [[10.1, -2.83], [12.17, -7.05]]
  - waypoints: [[0.06, 4.53], [-5.43, 5.42]]
  - waypoints: [[10.42, -4.57], [9.93, 0.35]]
  - waypoints: [[-6.83, -0.37], [1.42, 0.36]]
  - waypoints: [[5.6, 3.66], [26.64, 4.6]]
  - waypoints: [[0.39, -3.83], [-3.79, -5.39]]
  - waypoints: [[22.84, 0.97], [18.41, -3.87]]
  - waypoints: [[-8.05, -2.91], [-1.53, -4.03]]
  - waypoints: [[23.82, 4.95], [10.13, 3.5]]
  - waypoints: [[15.81, 0.74], [11.42, 3.28]]
  - waypoints: [[22.07, 0.71], [20.26, -1.77]]
  - waypoints: [[17.21, -3.32], [28.06, -3.81]]
  - waypoints: [[-1.51, -4.65], [-6.34, -2.26]]
