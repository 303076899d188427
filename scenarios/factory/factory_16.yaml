# dgap scenario; format in scenarios/README.md
name: factory_16
world: ../../worlds/factory.yaml
seed: 6708514419398536766
timeout: 300
robot:
  start: [5.44, 8.95]
  start_yaw: 0
  goal: [-6.65, -7.56]
agents:
  - waypoints: [[1.05, 9.17], [7.35, 8.61]]
  - waypoints: [[28.05, 9.93], [21.71, 8.83]]
  - waypoints: [[-4.36, 9.62], [6.88, 8.3]]
  - waypoints: [[2.84, 7.93], [8.84, 8.9]]
  - waypoints: [[-9.3, 10.2], [-2.03, 9.42]]
  - waypoints: [[-7.38, -7.77], [-9.48, -6.68]]
  - waypoints: [[8.25, 9.49], [-4.15, 9.78]]
  - waypoints: [[14.16, -9.96], [28.62, -9.9]]
  - waypoints: [[3.42, 10.29], [24.19, 10.27]]
  - waypoints: [[7.49, 8.58], [4.86, 7.41]]
  - waypoints: [[3.35, 9.04], [-0.39, 8.51]]
  - waypoints: [[25.76, 9.71], [29.34, 8.64]]
  - waypoints: [[-3.2, 8.64], [-7.33, 9.89]]
  - waypoints: [[29.64, 7.8], [23.95, 9.11]]
  - waypoints: [[27.28, 9.95], [29.84, 9.27]]
