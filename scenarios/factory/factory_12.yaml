# dgap scenario; format in scenarios/README.md
name: factory_12
world: ../../worlds/factory.yaml
seed: 4835270760492494889
timeout: 300
robot:
  start: [25.96, 4.82]
  start_yaw: 0
  goal: [-5.63, -3.32]
agents:
  - waypoints: [[5.06, -3.66], [7.35, -1.09]]
  - waypoints: [[9.79, -4], [10.14, 2.58]]
  - waypoints: [[9.67, -4.7], [9.46, -0.57]]
  - waypoints: [[27.56, 0.94], [29.2, 4.44]]
  - waypoints: [[22.91, 0.87], [20.7, -3.68]]
  - waypoints: [[9.32, 1.34], [12.44, 5.58]]
  - waypoints: [[7.87, 0.14], [12.73, 1.87]]
  - waypoints: [[14.28, 5.2], [9.67, 4.37]]
  - waypoints: [[-4.57, -4.3], [-7.88, -0.73]]
  - waypoints: [[12.01, 6.42], [11.74, 3.36]]
  - waypoints: [[10.38, -3.31], [10.05, -5.92]]
  - waypoints: [[13.37, 3.08], [6.76, -1.53]]
  - waypoints: [[10.62, -5.15], [10.97, -1.55]]
  - waypoints: [[18.91, 5.07], [28.33, 3.9]]
  - waypoints: [[6.26, 6.5], [8.54, 2.53]]
