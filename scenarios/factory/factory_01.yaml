# dgap scenario; format in scenarios/README.md
name: factory_01
world: ../../worlds/factory.yaml
seed: 12880678840887075191
timeout: 300
robot:
  start: [-1, 4.12]
  start_yaw: 0
  goal: [28.95, -5.01]
agents:
  - waypoints: [[10.22, 3.53], [9.86, -5.79]]
  - waypoints: [[-5.78, -3.05], [-8.08, -1.62]]
  - waypoints: [[10.24, -3.64], [11.39, 1.94]]
  - waypoints: [[8.94, 0.95], [7.25, -2.48]]
  - waypoints: [[18.36, 3.78], [14.63, 4.47]]
  - waypoints: [[7.85, 0.05], [22.51, 1.07]]
  - waypoints: [[21.32, -3.65], [22.75, -0.73]]
  - waypoints: [[25.04, -4.38], [19.93, 0.31]]
  - waypoints: [[-3.47, 3.9], [18.26, 3.76]]
  - waypoints: [[13.17, 2.89], [10.27, 6.34]]
  - waypoints: [[19.59, 8.39], [18.39, 5.36]]
  - waypoints: [[24.06, 3.9], [21.58, 5.47]]
  - waypoints: [[-7.15, -0.59], [-8.4, -5.23]]
  - waypoints: [[20.52, 0.56], [-6.46, 0.14]]
  - waypoints: [[25.46, 4.53], [23.37, 4.52]]
