# dgap scenario; format in scenarios/README.md
name: factory_08
world: ../../worlds/factory.yaml
seed: 9244283769971763688
timeout: 300
robot:
  start: [29.12, -3.84]
  start_yaw: 0
  goal: [-8.47, -3.11]
agents:
  - waypoints: [[9.85, -2.18], [14.57, 4.41]]
  - waypoints: [[11.65, 0.21], [5.52, 5.14]]
  - waypoints: [[9.47, 2.08], [10.97, -4.37]]
  - waypoints: [[6.43, -4.11], [10.72, 4.75]]
  - waypoints: [[13.43, 1.7], [7.27, -2.51]]
  - waypoints: [[26.19, 0.98], [10.27, 0.58]]
  - waypoints: [[8.28, -1.02], [9.82, -5.63]]
  - waypoints: [[-7.24, -1.19], [-5.26, -2.91]]
  - waypoints: [[28.12, 2.59], [18.9, 7.49]]
  - waypoints: [[20.74, 1.23], [20.03, -3.03]]
  - waypoints: [[9, 0.22], [10.01, 4.9]]
  - waypoints: [[22.33, 3.91], [14.28, 4.21]]
  - waypoints: [[9.82, -6.15], [9.98, -9.09]]
  - waypoints: [[10.93, -6.59], [11.48, 1.01]]
  - waypoints: [[26.36, 6.14], [19.83, 6.19]]
