# dgap scenario; format in scenarios/README.md
name: empty_05
world: ../../worlds/empty.yaml
seed: 7536924684742089695
timeout: 300
robot:
  start: [18.39, 4.6]
  start_yaw: 0
  goal: [7.11, 18.94]
agents:
  - waypoints: [[2.73, 2.35], [9.14, 14.59]]
  - waypoints: [[28.16, 3.45], [18.57, 4.97]]
  - waypoints: [[2.53, 9.18], [22.77, 8.79]]
  - waypoints: [[23.47, 14.03], [11.25, 13.21]]
  - waypoints: [[17.39, 11.43], [3.52, 14.96]]
  - waypoints: [[15.47, 20.33], [17.46, 16.03]]
  - waypoints: [[12.24, 19.69], [30.2, 2.5]]
  - waypoints: [[14.29, 8.39], [17.02, 11.01]]
  - waypoints: [[20.86, 8.71], [9.04, 13.15]]
  - waypoints: [[26.47, 6.19], [29.13, 7.32]]
  - waypoints: [[28.75, 20.26], [30.28, 10.67]]
  - waypoints: [[15.43, 21.77], [14.55, 18.88]]
  - waypoints: [[16.61, 14.8], [12.37, 22.66]]
  - waypoints: [[17.83, 1.01], [21.99, 1.44]]
  - waypoints: [[1.58, 7.52], [15.35, 7.07]]
