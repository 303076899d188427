# dgap scenario; format in scenarios/README.md
name: hospital_05
world: ../../worlds/hospital.yaml
seed: 7536924684742089695
timeout: 300
robot:
  start: [-4.92, 1.23]
  start_yaw: 0
  goal: [13.1, -1.61]
agents:
  - waypoints: [[-16.09, -0.78], [-8.04, -0.31]]
  - waypoints: [[3.01, -2.94], [2.44, 2.52]]
  - waypoints: [[-13.45, 3.76], [-13.76, 5.91]]
  - waypoints: [[7.15, -1.79], [6.43, 0.39]]
  - waypoints: [[7.02, 2.67], [5.62, 5.64]]
  - waypoints: [[-13.63, -7.95], [-15.48, -10.65]]
  - waypoints: [[-12.07, 3.97], [-15.13, 4.75]]
  - waypoints: [[-15.48, -11.46], [-15.05, -7.99]]
  - waypoints: [[-11.35, 5.77], [-12.34, -1.01]]
  - waypoints: [[8.06, -8.35], [11.16, -9.84]]
  - waypoints: [[-1, 0.79], [-1.5, -3.25]]
  - waypoints: [[-7.68, -1.65], [-5.23, -1.39]]
  - waypoints: [[15.52, 8.66], [16.76, 5.75]]
  - waypoints: [[-12.35, -3.54], [-12.76, 2.89]]
  - waypoints: [[14.89, 2.05], [15.95, -6.8]]
