# dgap scenario; format in scenarios/README.md
name: hospital_10
world: ../../worlds/hospital.yaml
seed: 15078698616355309388
timeout: 300
robot:
  start: [-16.39, -0.66]
  start_yaw: 0
  goal: [16.73, 10.08]
agents:
  - waypoints: [[11.54, 5.08], [12.32, 2.42]]
  - waypoints: [[-3.47, 10.4], [-5.22, 8.88]]
  - waypoints: [[-13.42, 0.75], [-13.68, -1.9]]
  - waypoints: [[16.48, -0.97], [16.36, 5.54]]
  - waypoints: [[15.79, 6.46], [15.78, -1.35]]
  - waypoints: [[-5.19, 8.79], [-2.77, 8.06]]
  - waypoints: [[16.04, -8.31], [14.49, 5.83]]
  - waypoints: [[-5.49, 6.03], [-15.28, 4.75]]
  - waypoints: [[-12.45, 1.65], [-13.7, 3.29]]
  - waypoints: [[-11.64, 0.42], [-14.42, 4.17]]
  - waypoints: [[-11.04, -0.79], [-6.87, -1.95]]
  - waypoints: [[-16.5, 4.22], [-12.21, 3.58]]
  - waypoints: [[-5.14, -3.24], [-9.88, -1.72]]
  - waypoints: [[4.81, -7.39], [3.53, -9.29]]
  - waypoints: [[-1.72, -0.08], [-1.42, 3.75]]
