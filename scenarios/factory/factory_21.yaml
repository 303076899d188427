# dgap scenario; format in scenarios/README.md
name: factory_21
world: ../../worlds/factory.yaml
seed: 8635554471664751683
timeout: 300
robot:
  start: [3.13, 0.07]
  start_yaw: 0
  goal: [19.86, -8.84]
agents:
  - waypoints: [[24.72, 4.68], [21.66, 4.17]]
  - waypoints: [[25.43, -3.54], [29.05, -4.27]]
  - waypoints: [[6.53, -0.17], [11.89, -5.45]]
  - waypoints: [[10.88, 5.74], [9.91, 1.28]]
  - waypoints: [[12.13, 2.79], [9.69, 0.05]]
  - waypoints: [[12.25, 3.57], [21.35, 4.94]]
  - waypoints: [[15.04, 1.82], [13.28, 3.05]]
  - waypoints: [[23.91, 0.86], [13.12, 0.44]]
  - waypoints: [[28.63, 3.04], [27.94, 1.01]]
  - waypoints: [[17.53, -4.64], [21.16, -0.67]]
  - waypoints: [[6.41, -3.55], [6.16, 0.09]]
  - waypoints: [[10.63, 7.64], [15.88, -0.11]]
  - waypoints: [[7.5, 0.29], [9.92, -1.18]]
  - waypoints: [[14.26, 1.89], [5.22, 5.5]]
  - waypoints: [[0.45, 2.24], [-2.55, 4.52]]
