# dgap scenario; format in scenarios/README.md
name: factory_07
world: ../../worlds/factory.yaml
seed: 16731814596596477950
timeout: 300
robot:
  start: [7.61, 9.17]
  start_yaw: 0
  goal: [28.86, 9.88]
agents:
  - waypoints: [[27.09, 9.03], [22.84, 7.91]]
  - waypoints: [[22.38, 8.03], [25.28, 9.09]]
  - waypoints: [[-9.28, 9.31], [-3.39, 9.68]]
  - waypoints: [[-2.53, 8.76], [-7.53, 9.43]]
  - waypoints: [[-1.12, 9.34], [4.93, 8.42]]
  - waypoints: [[-3.35, 9.88], [9.37, 8.82]]
  - waypoints: [[0.21, 10.12], [-1.78, 9.29]]
  - waypoints: [[23.48, 8.03], [22.99, 10.08]]
  - waypoints: [[26.41, 7.57], [24.96, 10.42]]
  - waypoints: [[28.58, 8.6], [24.52, 8.15]]
  - waypoints: [[-7.11, 9.86], [-2.23, 8.44]]
  - waypoints: [[-5.48, 10.02], [-7.87, 9.95]]
  - waypoints: [[28.86, 7.43], [27.4, 9.68]]
  - waypoints: [[3.88, 8.62], [-9.25, 9.59]]
  - waypoints: [[1.37, 8.8], [-3.87, 9.44]]
