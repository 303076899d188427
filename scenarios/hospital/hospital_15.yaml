# dgap scenario; format in scenarios/README.md
name: hospital_15
world: ../../worlds/hospital.yaml
seed: 10356946525688619726
timeout: 300
robot:
  start: [16.16, -6.97]
  start_yaw: 0
  goal: [-13.46, 2.79]
agents:
  - waypoints: [[8.48, 3.23], [5.84, 4.23]]
  - waypoints: [[11.32, -8.7], [7.5, -11.45]]
  - waypoints: [[14.76, -3.4], [15.52, 7.15]]
  - waypoints: [[-4.9, 4.61], [-5.92, 2.36]]
  - waypoints: [[-12.23, 2.92], [-14.14, 5.39]]
  - waypoints: [[10.48, -7.95], [9.73, -11.77]]
  - waypoints: [[-16.43, 4.05], [-5.21, 5.17]]
  - waypoints: [[-5.18, -3.55], [-13.24, 1.81]]
  - waypoints: [[-12.46, 4.45], [-13.84, -3.87]]
  - waypoints: [[0.36, -11.31], [-0.94, -8.02]]
  - waypoints: [[-8.39, -5.59], [-12.4, -5.43]]
  - waypoints: [[-13.64, -3.67], [-16.2, -3.24]]
  - waypoints: [[2.72, -3.58], [1.15, 0.98]]
  - waypoints: [[8.78, -9.99], [7.58, -7.23]]
  - waypoints: [[-8.36, -11.03], [-10.29, -7.87]]
