# dgap scenario; format in scenarios/README.md
name: hospital_09
world: ../../worlds/hospital.yaml
seed: 13206258595563752560
timeout: 300
robot:
  start: [-16.41, 5.4]
  start_yaw: 0
  goal: [11.87, 1.76]
agents:
  - waypoints: [[15.54, 5.35], [16.34, 11.68]]
  - waypoints: [[14.52, -7.58], [14.96, -3.55]]
  - waypoints: [[-12.49, 1.38], [-10.45, -0.66]]
  - waypoints: [[15.58, 9.01], [14.48, -3.23]]
  - waypoints: [[14.51, -3.62], [16.25, 7.11]]
  - waypoints: [[16.12, -9.76], [16.86, 8.46]]
  - waypoints: [[-8.63, -0.11], [-14.5, -0.81]]
  - waypoints: [[7.81, -9.27], [9.9, -8]]
  - waypoints: [[16.56, -0.11], [16.54, -11.08]]
  - waypoints: [[-7.58, -3.95], [-16.87, -4]]
  - waypoints: [[-0.23, -9.81], [0.01, -7.44]]
  - waypoints: [[16.9, -8.22], [15.36, 5.13]]
  - waypoints: [[14.71, 10.05], [14.42, 7.39]]
  - waypoints: [[15.14, 2.54], [15.55, -1.92]]
  - waypoints: [[-9.79, 11.11], [-10.95, 7.96]]
