# dgap scenario; format in scenarios/README.md
name: hospital_24
world: ../../worlds/hospital.yaml
seed: 6497305174220314044
timeout: 300
robot:
  start: [-16.43, -7.86]
  start_yaw: 0
  goal: [12.44, 11.34]
agents:
  - waypoints: [[12.69, 1.79], [12.93, 4.17]]
  - waypoints: [[-12.99, 2.19], [-15.66, 5.84]]
  - waypoints: [[-6.52, -0.77], [-9.74, -3.44]]
  - waypoints: [[-0.97, -2.3], [-2.44, -0.59]]
  - waypoints: [[16.27, -4.56], [16.75, -10.07]]
  - waypoints: [[-8.2, 5.71], [0.43, 6.04]]
  - waypoints: [[11.01, 7.82], [12.67, 11.37]]
  - waypoints: [[-14.06, 0.87], [-14, 3.14]]
  - waypoints: [[-6.79, 4.11], [-5.64, 5.79]]
  - waypoints: [[-13.7, 2.45], [-7.08, -3.43]]
  - waypoints: [[16.57, 8.11], [14.43, -4.83]]
  - waypoints: [[-10.04, -2.28], [-6.68, -0.44]]
  - waypoints: [[2.62, -4.28], [2.62, 0.1]]
  - waypoints: [[16, 8.77], [16.62, 11.59]]
  - waypoints: [[14.76, 8.2], [14.85, -1.63]]
