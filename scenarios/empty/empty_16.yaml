# dgap scenario; format in scenarios/README.md
name: empty_16
world: ../../worlds/empty.yaml
seed: 6708514419398536766
timeout: 300
robot:
  start: [13.91, 3.59]
  start_yaw: 0
  goal: [6.36, 22.6]
agents:
  - waypoints: [[6.69, 22.55], [21.35, 12.81]]
  - waypoints: [[6.84, 18.15], [4.8, 14.53]]
  - waypoints: [[13.55, 13.85], [27.92, 19.45]]
  - waypoints: [[2.02, 18.52], [22.99, 12.9]]
  - waypoints: [[21.4, 7.05], [27.48, 13.67]]
  - waypoints: [[12.94, 8.64], [14.53, 10.81]]
  - waypoints: [[17.13, 1.62], [7.74, 20.4]]
  - waypoints: [[3.9, 6.35], [7.42, 13.4]]
  - waypoints: [[18.17, 18.05], [26.66, 13.3]]
  - waypoints: [[20.97, 6.19], [14.71, 20.73]]
  - waypoints: [[4.58, 11.33], [21.13, 15.22]]
  - waypoints: [[18.96, 10.73], [28.68, 6]]
  - waypoints: [[5.98, 9.43], [12.24, 11.59]]
  - waypoints: [[4.47, 20.62], [19.2, 11.74]]
  - waypoints: [[9.19, 10.72], [25.87, 14.62]]
