# dgap scenario; format in scenarios/README.md
name: hospital_07
world: ../../worlds/hospital.yaml
seed: 16731814596596477950
timeout: 300
robot:
  start: [16.87, -10.67]
  start_yaw: 0
  goal: [-2.65, -2.25]
agents:
  - waypoints: [[14.93, 10.71], [11.16, 9.34]]
  - waypoints: [[5.28, -3.53], [6.79, 0.19]]
  - waypoints: [[16.58, -7.19], [16.29, 7.74]]
  - waypoints: [[-15.18, 5.86], [-12.85, 4.55]]
  - waypoints: [[16.81, 2.86], [16.13, -7.99]]
  - waypoints: [[-16.09, -5.61], [-4.25, -5.64]]
  - waypoints: [[10.13, -10.42], [8.31, -8.46]]
  - waypoints: [[-13.06, -1.15], [-13.49, 3.97]]
  - waypoints: [[16.74, 4.97], [15.01, -11.08]]
  - waypoints: [[11.94, 6.35], [10.27, 2.46]]
  - waypoints: [[14.53, 9.35], [16.35, -9.65]]
  - waypoints: [[16.38, 6.55], [15.58, -5.46]]
  - waypoints: [[14.64, 2.84], [16.76, -11.16]]
  - waypoints: [[16.19, -7.87], [15.05, 8.54]]
  - waypoints: [[-10.56, 4.61], [-13.64, 4.82]]
