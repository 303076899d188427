# dgap scenario; format in scenarios/README.md
name: hospital_22
world: ../../worlds/hospital.yaml
seed: 17533906277824890361
timeout: 300
robot:
  start: [12.94, -8.49]
  start_yaw: 0
  goal: [-4.17, 10.34]
agents:
  - waypoints: [[10.92, -11.15], [11.27, -7.99]]
  - waypoints: [[3.07, -7.95], [4.56, -10.44]]
  - waypoints: [[-14.04, -0.29], [-6.17, -1.86]]
  - waypoints: [[-13.85, 0.93], [-11.42, 4.84]]
  - waypoints: [[-5.44, -1.14], [-6.74, -3.67]]
  - waypoints: [[3.37, -1.21], [1.5, -0.16]]
  - waypoints: [[-1.03, 2.04], [-3.06, -1.42]]
  - waypoints: [[16.55, -3.11], [16.05, -10.53]]
  - waypoints: [[11.06, -7.52], [12.37, -9.19]]
  - waypoints: [[16.66, 2.22], [15.38, 5.7]]
  - waypoints: [[14.73, 11.74], [16.29, -0.29]]
  - waypoints: [[-6.05, -1.52], [-5.34, 1.64]]
  - waypoints: [[6.05, 4.92], [7.49, 2]]
  - waypoints: [[-14.3, -7.26], [-15.05, -11.7]]
  - waypoints: [[-4.92, 9.92], [-6.62, -0.47]]
