# dgap scenario; format in scenarios/README.md
name: factory_22
world: ../../worlds/factory.yaml
seed: 17533906277824890361
timeout: 300
robot:
  start: [2.91, -0.14]
  start_yaw: 0
  goal: [28.33, 0.96]
agents:
  - waypoints: [[14.43, 5.27], [15.07, 1.06]]
  - waypoints: [[12.54, 2.63], [7.42, -2.3]]
  - waypoints: [[8.6, -3.49], [-2.66, -5.11]]
  - waypoints: [[7.01, 0.3], [12.25, 4.04]]
  - waypoints: [[29.23, -4.31], [18.83, -2.55]]
  - waypoints: [[22.84, 1.33], [11.61, 0.26]]
  - waypoints: [[26.07, 5.65], [12.73, 3.61]]
  - waypoints: [[17.52, 2.85], [19.61, 6.3]]
  - waypoints: [[25.2, 0.58], [14.91, 0.18]]
  - waypoints: [[-7.09, -4.02], [-8.47, 0.7]]
  - waypoints: [[8.75, -0.23], [2.66, -0.24]]
  - waypoints: [[5.94, -4.32], [6.82, -1.41]]
  - waypoints: [[7.83, -0.21], [-6.74, 0.62]]
  - waypoints: [[8.83, 3.4], [16.61, 0.84]]
  - waypoints: [[10.44, 5.61], [12.93, 4.96]]
