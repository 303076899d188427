# dgap scenario; format in scenarios/README.md
name: empty_24
world: ../../worlds/empty.yaml
seed: 6497305174220314044
timeout: 300
robot:
  start: [15.14, 17.82]
  start_yaw: 0
  goal: [27.24, 3.09]
agents:
  - waypoints: [[25.77, 18.23], [22.05, 7.41]]
  - waypoints: [[4.89, 20.11], [11.46, 14.61]]
  - waypoints: [[22.19, 1.34], [28.24, 19.33]]
  - waypoints: [[21.33, 18], [12.94, 22.54]]
  - waypoints: [[25.02, 3.03], [30.1, 13.53]]
  - waypoints: [[18.53, 10.4], [29.34, 12.8]]
  - waypoints: [[10.77, 1.91], [20.34, 1.35]]
  - waypoints: [[9.7, 10.3], [29.88, 21.99]]
  - waypoints: [[25.61, 22.45], [21.45, 6.11]]
  - waypoints: [[25.81, 5.44], [23.79, 15.39]]
  - waypoints: [[9.61, 17.59], [16.74, 15.9]]
  - waypoints: [[23.65, 17.94], [30.36, 4.76]]
  - waypoints: [[19.74, 16.69], [6.72, 12.87]]
  - waypoints: [[6.8, 6.63], [27.35, 13.86]]
  - waypoints: [[25.82, 6.87], [12.18, 11.65]]
