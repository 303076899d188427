# dgap scenario; format in scenarios/README.md
name: hospital_13
world: ../../worlds/hospital.yaml
seed: 7777882645048870392
timeout: 300
robot:
  start: [15.07, -9.7]
  start_yaw: 0
  goal: [10.56, 9.2]
agents:
  - waypoints: [[16.61, -0.16], [14.93, -8.09]]
  - waypoints: [[-14.78, -8.62], [-13.15, -10.58]]
  - waypoints: [[14.58, 4.54], [16.09, 8.62]]
  - waypoints: [[14.7, 2.37], [16.69, -5.79]]
  - waypoints: [[5.74, -5.51], [10.35, -5.5]]
  - waypoints: [[15.45, -3.18], [16.21, 1.1]]
  - waypoints: [[15.62, 8.85], [16.67, -6.76]]
  - waypoints: [[-5.43, -2.34], [-5.74, 3.82]]
  - waypoints: [[16.35, 10.66], [14.7, -0.81]]
  - waypoints: [[-14.45, 9.89], [-14.75, 5.75]]
  - waypoints: [[15.11, 10.6], [15.27, 3.54]]
  - waypoints: [[-6.48, -1.15], [-7.63, -4.35]]
  - waypoints: [[-5.17, 2.41], [-5.99, -3.4]]
  - waypoints: [[-8.94, -10.84], [-9.58, -7.49]]
  - waypoints: [[13.38, -5.4], [-8.82, -5.52]]
