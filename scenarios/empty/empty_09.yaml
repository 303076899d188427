# dgap scenario; format in scenarios/README.md
name: empty_09
world: ../../worlds/empty.yaml
seed: 13206258595563752560
timeout: 300
robot:
  start: [27.09, 22.47]
  start_yaw: 0
  goal: [3.27, 6.79]
agents:
  - waypoints: [[18.29, 2.1], [2.8, 20.38]]
  - waypoints: [[20.8, 12.1], [24.29, 17.3]]
  - waypoints: [[26.41, 14.84], [4.48, 8.06]]
  - waypoints: [[29.3, 4.44], [13.14, 18.5]]
  - waypoints: [[10.63, 19.9], [18.13, 17]]
  - waypoints: [[14.15, 9.47], [2.48, 6.8]]
  - waypoints: [[9.55, 7.86], [9.58, 20.01]]
  - waypoints: [[29.99, 12.55], [18.09, 0.98]]
  - waypoints: [[23.76, 21.89], [13.13, 6.3]]
  - waypoints: [[9.65, 15.33], [13.09, 7.65]]
  - waypoints: [[26.77, 19.07], [25.32, 21.59]]
  - waypoints: [[21.67, 17.56], [2.23, 17.55]]
  - waypoints: [[14.68, 21.23], [25.91, 8.9]]
  - waypoints: [[25.1, 17.63], [30.49, 1.62]]
  - waypoints: [[5.61, 8.55], [3.85, 4.31]]
