# dgap scenario; format in scenarios/README.md
name: factory_24
world: ../../worlds/factory.yaml
seed: 6497305174220314044
timeout: 300
robot:
  start: [-4.63, -7.42]
  start_yaw: 0
  goal: [25.77, 9.26]
agents:
  - waypoints: [[29.92, 8.79], [26.71, 10.27]]
  - waypoints: [[28.18, 8.25], [27.3, 10.13]]
  - waypoints: [[29.1, 9.66], [22.32, 10.41]]
  - waypoints: [[-5.93, 10], [-9.29, 8.89]]
  - waypoints: [[9.25, 10.25], [3.24, 10.35]]
  - waypoints: [[6.97, 7.64], [4.58, 10.19]]
  - waypoints: [[-6.91, -6.91], [-2.23, -8.04]]
  - waypoints: [[-2.69, 8.84], [8.27, 8.76]]
  - waypoints: [[-5.81, 8.47], [2.64, 9.16]]
  - waypoints: [[6.64, 9.97], [4.92, 7.92]]
  - waypoints: [[28.31, 7.44], [29.01, 9.76]]
  - waypoints: [[-6.48, 9.38], [7.99, 7.99]]
  - waypoints: [[-4.78, 10.42], [4.91, 9.81]]
  - waypoints: [[2.21, 9.42], [-1.72, 8.63]]
  - waypoints: [[7.64, 10.26], [24.12, 10.34]]
