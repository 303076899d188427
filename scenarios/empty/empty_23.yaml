# dgap scenario; format in scenarios/README.md
name: empty_23
world: ../../worlds/empty.yaml
seed: 1821456681258822550
timeout: 300
robot:
  start: [26.61, 5.18]
  start_yaw: 0
  goal: [8.02, 22.37]
agents:
  - waypoints: [[9.89, 4.8], [9.26, 14.11]]
  - waypoints: [[10.84, 9.12], [8.67, 15.17]]
  - waypoints: [[18.35, 1.03], [7.51, 9.87]]
  - waypoints: [[26.56, 10.43], [29.57, 20.39]]
  - waypoints: [[20.42, 14.07], [3.3, 6.76]]
  - waypoints: [[7.73, 2.23], [7.95, 18.05]]
  - waypoints: [[14.43, 20.16], [9.7, 10.59]]
  - waypoints: [[17.67, 8.17], [1.5, 12.66]]
  - waypoints: [[15.57, 6.37], [2.45, 21.59]]
  - waypoints: [[7.58, 1.28], [26.07, 13.89]]
  - waypoints: [[11.52, 11.23], [18.11, 1.98]]
  - waypoints: [[7.34, 15.08], [20.73, 1.41]]
  - waypoints: [[25.58, 13.94], [5.99, 14.94]]
  - waypoints: [[19.18, 12.13], [5.47, 11.55]]
  - waypoints: [[29.69, 17.1], [17.32, 3.4]]
