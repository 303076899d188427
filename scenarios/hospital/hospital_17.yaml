# dgap scenario; format in scenarios/README.md
name: hospital_17
world: ../../worlds/hospital.yaml
seed: 4036437470129395734
timeout: 300
robot:
  start: [9.81, 10.54]
  start_yaw: 0
  goal: [-13.15, 2.12]
agents:
  - waypoints: [[-6.9, -2.67], [-5.61, 5.36]]
  - waypoints: [[11.98, 0.42], [11.63, -3.33]]
  - waypoints: [[-7.81, -2.72], [-13.36, 1.11]]
  - waypoints: [[-2.62, 0.97], [-1.11, -2]]
  - waypoints: [[5.28, 8.68], [11.94, 8.3]]
  - waypoints: [[15.23, -3.35], [16.18, 7.24]]
  - waypoints: [[-15.74, 11.69], [-13.16, 7.77]]
  - waypoints: [[-5.66, -3], [-5.72, 4.91]]
  - waypoints: [[16.28, -10.55], [14.09, -5.51]]
  - waypoints: [[16.28, 8.43], [15.37, -10.55]]
  - waypoints: [[-12.11, 3.42], [-7.53, 4.69]]
  - waypoints: [[-8.79, -1.56], [-13.81, 2.49]]
  - waypoints: [[-14.01, 0.19], [-14.21, -3.77]]
  - waypoints: [[-5.15, -2.16], [-15.72, -0.46]]
  - waypoints: [[-1.43, 1.37], [-3.56, 1.62]]
