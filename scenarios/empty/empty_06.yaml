# dgap scenario; format in scenarios/README.md
name: empty_06
world: ../../worlds/empty.yaml
seed: 7087927330962219517
timeout: 300
robot:
  start: [27.27, 21.15]
  start_yaw: 0
  goal: [14.61, 2.36]
agents:
  - waypoints: [[12.32, 5.15], [2.56, 19.39]]
  - waypoints: [[22.8, 1.79], [14.74, 2.27]]
  - waypoints: [[22.53, 4.02], [11.7, 12.8]]
  - waypoints: [[19.77, 17.02], [28.92, 21.28]]
  - waypoints: [[24.62, 6.59], [24.68, 14.97]]
  - waypoints: [[7.77, 4.07], [12.94, 5.09]]
  - waypoints: [[9.24, 13.72], [5.11, 3.24]]
  - waypoints: [[1.25, 17.28], [27.97, 21.22]]
  - waypoints: [[16.67, 20.01], [25.61, 17.67]]
  - waypoints: [[29.31, 7.44], [3.25, 3.09]]
  - waypoints: [[4.76, 2.42], [9.58, 6.03]]
  - waypoints: [[4.24, 17.52], [9.18, 16.58]]
  - waypoints: [[4.77, 7.42], [17.25, 19.42]]
  - waypoints: [[5.19, 4.42], [15.98, 5.68]]
  - waypoints: [[29.82, 23.01], [5.68, 17.5]]
