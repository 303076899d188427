# dgap scenario; format in scenarios/README.md
name: hospital_02
world: ../../worlds/hospital.yaml
seed: 16203691694136904382
timeout: 300
robot:
  start: [13.2, -7.96]
  start_yaw: 0
  goal: [-11.57, -9.58]
agents:
  - waypoints: [[-13.18, -8.65], [-15.15, -10.96]]
  - waypoints: [[6.72, 7.94], [8.34, 11.83]]
  - waypoints: [[8.87, -8], [9.89, -10.04]]
  - waypoints: [[-4.98, 9.91], [-2.79, 8.17]]
  - waypoints: [[-3.58, -8.17], [-5.79, -9.54]]
  - waypoints: [[15.4, -1.49], [15.23, -3.82]]
  - waypoints: [[-5.17, 5.29], [-5.2, -1.5]]
  - waypoints: [[14.58, 0.88], [15.85, -7.62]]
  - waypoints: [[-7.63, -4.32], [-12.38, 1]]
  - waypoints: [[15.89, 7.9], [14.65, 10.99]]
  - waypoints: [[16.11, 7.14], [15.42, 2.56]]
  - waypoints: [[-8.6, 4.17], [-15.21, 4.24]]
  - waypoints: [[-5.58, -0.03], [-7.34, -3.84]]
  - waypoints: [[-13.56, 0.2], [-10.94, -0.76]]
  - waypoints: [[-7.59, -3.18], [-5.68, -1.31]]
