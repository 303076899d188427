# dgap scenario; format in scenarios/README.md
name: hospital_18
world: ../../worlds/hospital.yaml
seed: 9459264389105574654
timeout: 300
robot:
  start: [-10.09, 11.34]
  start_yaw: 0
  goal: [-8.47, -8.22]
agents:
  - waypoints: [[-8.71, -10.36], [-11.18, -8.95]]
  - waypoints: [[16.03, -4.44], [15.78, 6.01]]
  - waypoints: [[-11.5, -1.58], [-11.86, 4.73]]
  - waypoints: [[-7.47, -4.9], [-6.26, 0.01]]
  - waypoints: [[15.6, -7.53], [14.56, -4.74]]
  - waypoints: [[11.99, 3.02], [12.28, 6.51]]
  - waypoints: [[-5.17, -0.47], [-9.16, -0.6]]
  - waypoints: [[15.32, -5.65], [16.74, 8.21]]
  - waypoints: [[15.02, 2.41], [14.62, -1.71]]
  - waypoints: [[-3.31, -2.5], [-3.2, 4]]
  - waypoints: [[15.45, -11.32], [14.81, -2.69]]
  - waypoints: [[-12.11, 1.78], [-12.91, -2.82]]
  - waypoints: [[-3.67, -9.63], [-6.89, -8.53]]
  - waypoints: [[15.05, 10.77], [15.33, -3.53]]
  - waypoints: [[-13.73, 0.65], [-13.29, 3.73]]
