# dgap scenario; format in scenarios/README.md
name: factory_15
world: ../../worlds/factory.yaml
seed: 10356946525688619726
timeout: 300
robot:
  start: [5.92, -0.71]
  start_yaw: 0
  goal: [29.17, -9.07]
agents:
  - waypoints: [[-5.21, -4.1], [-3.12, -3.41]]
  - waypoints: [[19.86, 4.4], [28.59, 6.23]]
  - waypoints: [[24.45, 6.12], [28.67, 5.8]]
  - waypoints: [[21.46, 0.08], [1.99, 0.18]]
  - waypoints: [[3.47, 3.82], [23.98, 4.55]]
  - waypoints: [[-5.28, 4.49], [12.64, 4.11]]
  - waypoints: [[11.76, -6.06], [17.37, -5.83]]
  - waypoints: [[4.79, 4.79], [-1.97, 3.72]]
  - waypoints: [[5.19, -4.04], [10.77, 0.5]]
  - waypoints: [[10.17, -1.44], [12.64, 5.24]]
  - waypoints: [[17.36, 3.25], [15.84, 4.91]]
  - waypoints: [[1.57, -3.94], [-0.34, -5.59]]
  - waypoints: [[10.55, 0.06], [4.04, -3.47]]
  - waypoints: [[19.43, 3.39], [19.65, 9.41]]
  - waypoints: [[8.42, -0.8], [11.75, 6.17]]
