# dgap scenario; format in scenarios/README.md
name: empty_01
world: ../../worlds/empty.yaml
seed: 12880678840887075191
timeout: 300
robot:
  start: [2.3, 19.79]
  start_yaw: 0
  goal: [27.39, 1.06]
agents:
  - waypoints: [[7.2, 1.66], [29.83, 13.02]]
  - waypoints: [[2.67, 3.97], [29.15, 6.07]]
  - waypoints: [[26.22, 17.16], [5.39, 2.27]]
  - waypoints: [[11.39, 12.44], [5.68, 2.91]]
  - waypoints: [[7.99, 5.08], [20.75, 22.32]]
  - waypoints: [[15.79, 4.58], [7.27, 3.82]]
  - waypoints: [[9.63, 2.01], [14.26, 9.09]]
  - waypoints: [[8.34, 4.24], [10.68, 19.01]]
  - waypoints: [[16.01, 8.17], [25.62, 10.41]]
  - waypoints: [[12.74, 6.54], [3.73, 2.27]]
  - waypoints: [[9.92, 10.67], [29.65, 8.22]]
  - waypoints: [[30.44, 15.61], [5.81, 21.24]]
  - waypoints: [[28.78, 6.57], [25.94, 4.4]]
  - waypoints: [[1.27, 14.44], [28.64, 22.77]]
  - waypoints: [[3.73, 8.15], [28.4, 2.43]]
