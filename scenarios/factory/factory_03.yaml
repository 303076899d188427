# dgap scenario; format in scenarios/README.md
name: factory_03
world: ../../worlds/factory.yaml
seed: 4454391740435665690
timeout: 300
robot:
  start: [29.94, 8.18]
  start_yaw: 0
  goal: [-6.7, 9.89]
agents:
  - waypoints: [[-8.62, 10], [9.33, 9.78]]
  - waypoints: [[1.54, 9.04], [-1.57, 8.75]]
  - waypoints: [[22.25, 9.88], [22.11, 7.44]]
  - waypoints: [[4.3, 10.23], [5.06, 8.19]]
  - waypoints: [[1.91, 7.76], [8.02, 10.45]]
  - waypoints: [[3.1, 8.11], [8.81, 8.73]]
  - waypoints: [[-3.48, 10.2], [3.39, 10.17]]
  - waypoints: [[-0.3, 9.66], [-8.12, 8.9]]
  - waypoints: [[4.7, 7.4], [0.8, 9.2]]
  - waypoints: [[28.75, 10.43], [6.81, 10.49]]
  - waypoints: [[7.45, -9.96], [17.75, -9.92]]
  - waypoints: [[9.07, 10.05], [4.19, 8.47]]
  - waypoints: [[-7.59, -7.64], [-9.31, -9.45]]
  - waypoints: [[6.61, 8.06], [-6.09, 10.02]]
  - waypoints: [[2.83, 6.94], [6.35, 9.91]]
