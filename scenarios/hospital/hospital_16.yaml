# dgap scenario; format in scenarios/README.md
name: hospital_16
world: ../../worlds/hospital.yaml
seed: 6708514419398536766
timeout: 300
robot:
  start: [15.31, 11.75]
  start_yaw: 0
  goal: [10.67, -8.18]
agents:
  - waypoints: [[10.62, -10.79], [8.45, -8.49]]
  - waypoints: [[16.29, 7.85], [14.9, 2.54]]
  - waypoints: [[-10.6, 10.07], [-9.73, 5.02]]
  - waypoints: [[-5.73, 3.12], [-7.03, -4.83]]
  - waypoints: [[16.12, 6.93], [16.66, -1.99]]
  - waypoints: [[-1.48, -3.07], [-2.17, 3.29]]
  - waypoints: [[-13.83, 1.54], [-10.34, -1.61]]
  - waypoints: [[16.49, 4.24], [15.32, 9.67]]
  - waypoints: [[14.42, -6.02], [16.5, 10.9]]
  - waypoints: [[15.99, -9.98], [16.42, 6.83]]
  - waypoints: [[14.82, 8.29], [14.55, -8.67]]
  - waypoints: [[-6.07, -1.57], [-16.34, -0.69]]
  - waypoints: [[-3.9, -5.62], [6.57, -5.37]]
  - waypoints: [[-1.63, -0.92], [-2.59, 3.53]]
  - waypoints: [[16.84, 3.04], [14.9, 0.91]]
