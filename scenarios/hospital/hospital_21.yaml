# dgap scenario; format in scenarios/README.md
name: hospital_21
world: ../../worlds/hospital.yaml
seed: 8635554471664751683
timeout: 300
robot:
  start: [14.79, 6.31]
  start_yaw: 0
  goal: [4.38, -9.54]
agents:
  - waypoints: [[-4.94, -1.94], [-5.27, 2.13]]
  - waypoints: [[11.07, 6.11], [10.58, 2.32]]
  - waypoints: [[-14.88, -8.18], [-15.41, -11.39]]
  - waypoints: [[-16.7, 4.54], [-8.76, 5.21]]
  - waypoints: [[14.55, -4.78], [14.49, 7.98]]
  - waypoints: [[16.29, 3.4], [15.68, 0.92]]
  - waypoints: [[16.88, -10.15], [16.78, 0.48]]
  - waypoints: [[-11.52, -1.36], [-12.62, 0.36]]
  - waypoints: [[-11.4, 3.26], [-13.55, 3.87]]
  - waypoints: [[9.46, -5.63], [9.46, -8.37]]
  - waypoints: [[2.94, 8.01], [0.38, 8.8]]
  - waypoints: [[6.76, 6.19], [7.2, -2.9]]
  - waypoints: [[-9.31, 7.83], [-7.95, 10.39]]
  - waypoints: [[-1.97, -2.92], [-0, -1.07]]
  - waypoints: [[-9.25, -2.56], [-12.69, 3.08]]
