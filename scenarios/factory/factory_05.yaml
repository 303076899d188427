# dgap scenario; format in scenarios/README.md
name: factory_05
world: ../../worlds/factory.yaml
seed: 7536924684742089695
timeout: 300
robot:
  start: [-3.47, -8.05]
  start_yaw: 0
  goal: [5.7, 8.19]
agents:
  - waypoints: [[-8.6, -7.43], [-9.19, -9.68]]
  - waypoints: [[-9.29, -10], [-6.82, -8.65]]
  - waypoints: [[3.11, 10.39], [21.48, 10.34]]
  - waypoints: [[17.3, 10.39], [-5.68, 10]]
  - waypoints: [[0.84, 8.92], [3.41, 9.22]]
  - waypoints: [[27.63, 9.89], [21.5, 9.64]]
  - waypoints: [[-8.02, 9.62], [7.7, 8.87]]
  - waypoints: [[25.78, 9.11], [23.86, 9.95]]
  - waypoints: [[5.68, 7.52], [3.95, 8.66]]
  - waypoints: [[22.59, 7.72], [26.79, 7.83]]
  - waypoints: [[8.55, 8.98], [-8.32, 9.16]]
  - waypoints: [[1.75, 7.32], [0.79, 9.31]]
  - waypoints: [[22.35, 9.7], [29.04, 9.15]]
  - waypoints: [[11.79, 10.33], [-5.26, 10.4]]
  - waypoints: [[-8.85, -6.43], [-5.02, -8.64]]
