# dgap scenario; format in scenarios/README.md
name: factory_14
world: ../../worlds/factory.yaml
seed: 7537474746931139595
timeout: 300
robot:
  start: [26.84, -7.94]
  start_yaw: 0
  goal: [16.14, 7.47]
agents:
  - waypoints: [[15.78, 3.86], [10.48, 5.4]]
  - waypoints: [[21.09, -1.32], [20.61, -4.32]]
  - waypoints: [[12.91, 2.95], [4.87, -3.23]]
  - waypoints: [[14.54, 3.34], [-0.73, 3.81]]
  - waypoints: [[14.32, 1.97], [5.35, -3.59]]
  - waypoints: [[23.78, -3.23], [28.35, -3.47]]
  - waypoints: [[23.48, 1.13], [15.8, 0.21]]
  - waypoints: [[7.13, -3], [9.98, -1.9]]
  - waypoints: [[15.09, 2.47], [5.86, -4.07]]
  - waypoints: [[16.1, -2.82], [18.62, -2.63]]
  - waypoints: [[21.9, 0.89], [20.74, -1.14]]
  - waypoints: [[6.78, 5.8], [-1, 2.64]]
  - waypoints: [[10.83, -4.45], [10.13, 5.69]]
  - waypoints: [[9.34, 2.06], [12.06, 3.52]]
  - waypoints: [[6.2, -3.31], [15.02, 3.03]]
