# dgap scenario; format in scenarios/README.md
name: hospital_11
world: ../../worlds/hospital.yaml
seed: 17860765233528978572
timeout: 300
robot:
  start: [15.64, 1.54]
  start_yaw: 0
  goal: [-12.48, 2.53]
agents:
  - waypoints: [[15.45, 10.29], [14.63, -3.36]]
  - waypoints: [[14.96, -7.69], [16.05, 7.47]]
  - waypoints: [[10.16, -8.17], [12.28, -7.23]]
  - waypoints: [[-9.89, 8.08], [-7.99, 10.2]]
  - waypoints: [[-0.2, -7.73], [-2.44, -11.9]]
  - waypoints: [[15.22, 9.39], [14.48, -10.29]]
  - waypoints: [[-13.44, -0.07], [-6.63, -3.43]]
  - waypoints: [[-7.31, -1.78], [-10.92, 0.3]]
  - waypoints: [[14.52, 10.81], [14.94, -8.22]]
  - waypoints: [[-11.11, 4.38], [-4.71, 4.48]]
  - waypoints: [[-13.49, -1.84], [-10.74, 5.33]]
  - waypoints: [[-3.67, -7.34], [-5.61, -10.51]]
  - waypoints: [[-8.45, -3.17], [-12.42, 2.56]]
  - waypoints: [[-13.67, -5.53], [-7.59, -5.43]]
  - waypoints: [[-9.3, 5.29], [-15.49, 3.96]]
