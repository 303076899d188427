# dgap scenario; format in scenarios/README.md
name: hospital_23
world: ../../worlds/hospital.yaml
seed: 1821456681258822550
timeout: 300
robot:
  start: [9.72, -0.6]
  start_yaw: 0
  goal: [-13.05, 10.48]
agents:
  - waypoints: [[-13.97, 3.9], [-8.84, -2.43]]
  - waypoints: [[7.91, 8.06], [7.66, 11.78]]
  - waypoints: [[-1.69, 3.1], [-0.14, -3.76]]
  - waypoints: [[-3.96, 9.3], [-6, 9.06]]
  - waypoints: [[-7.96, -3.23], [-5.04, -1.15]]
  - waypoints: [[15.46, 4.73], [15.37, 2]]
  - waypoints: [[-0.73, -5.8], [3.41, -5.4]]
  - waypoints: [[7.24, -1.99], [6.6, 4.36]]
  - waypoints: [[16.82, 11.03], [15.58, 2.03]]
  - waypoints: [[-2.55, 1.19], [-3.49, -2.08]]
  - waypoints: [[15.44, -2.37], [15.77, 10.36]]
  - waypoints: [[15.27, -10.35], [14.45, -4.2]]
  - waypoints: [[-8.86, 11.86], [-7.54, 8.5]]
  - waypoints: [[14.49, -10.16], [15.62, 1.15]]
  - waypoints: [[-1.99, -0.16], [-0.47, -2.29]]
