# dgap scenario; format in scenarios/README.md
name: empty_08
world: ../../worlds/empty.yaml
seed: 9244283769971763688
timeout: 300
robot:
  start: [14.46, 21.79]
  start_yaw: 0
  goal: [28.29, 1.46]
agents:
  - waypoints: [[14.3, 17.37], [27.92, 14.9]]
  - waypoints: [[8.73, 9.77], [9.49, 4.63]]
  - waypoints: [[7.37, 9.16], [22.93, 11.42]]
  - waypoints: [[14.78, 14.83], [1.58, 5.12]]
  - waypoints: [[11.02, 9.75], [25.23, 1.76]]
  - waypoints: [[24.56, 13.79], [29.7, 2.34]]
  - waypoints: [[7.19, 1.95], [25, 11.38]]
  - waypoints: [[13.95, 4.54], [23.76, 19.79]]
  - waypoints: [[12.72, 6.56], [25.24, 5.17]]
  - waypoints: [[4.9, 11.12], [23.19, 3.84]]
  - waypoints: [[7.76, 14.44], [28.22, 14.11]]
  - waypoints: [[18.33, 9.84], [6.52, 20.93]]
  - waypoints: [[19.47, 14.65], [14.11, 9.08]]
  - waypoints: [[24.1, 5], [14.69, 5.25]]
  - waypoints: [[7.47, 22.62], [24.34, 2.15]]
