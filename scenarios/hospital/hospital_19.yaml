# dgap scenario; format in scenarios/README.md
name: hospital_19
world: ../../worlds/hospital.yaml
seed: 10071515145290247935
timeout: 300
robot:
  start: [16.44, -11.41]
  start_yaw: 0
  goal: [-13.37, 11.56]
agents:
  - waypoints: [[-13.87, 0.32], [-9.95, 6.17]]
  - waypoints: [[-5.72, -0.64], [-5.47, 5.66]]
  - waypoints: [[-5.33, -2.47], [-14.49, -0.62]]
  - waypoints: [[16.73, 7.43], [15.45, 4.05]]
  - waypoints: [[14.72, 10.2], [16.48, 7.88]]
  - waypoints: [[16.72, -9.01], [15.01, -0.91]]
  - waypoints: [[7.15, 1.98], [6.69, -0.84]]
  - waypoints: [[14.53, -1.01], [16.71, 2.98]]
  - waypoints: [[-11.9, 5.11], [-5.96, 5.91]]
  - waypoints: [[16.15, 11.89], [15.97, 9.73]]
  - waypoints: [[6.76, 5.9], [7.62, 2.49]]
  - waypoints: [[5.36, 4.4], [7.7, 3.11]]
  - waypoints: [[-11.05, 4.49], [-15.26, 6.11]]
  - waypoints: [[7.91, -10.57], [13.01, -7.8]]
  - waypoints: [[6.28, 2.89], [6.09, 6.01]]
