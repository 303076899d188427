# dgap scenario; format in scenarios/README.md
name: empty_17
world: ../../worlds/empty.yaml
seed: 4036437470129395734
timeout: 300
robot:
  start: [29.23, 14.89]
  start_yaw: 0
  goal: [8.46, 1.99]
agents:
  - waypoints: [[14.3, 8.98], [9.12, 0.91]]
  - waypoints: [[8.95, 6.46], [10.28, 18.42]]
  - waypoints: [[9.53, 19.63], [11.66, 9.8]]
  - waypoints: [[30.44, 4.8], [30.36, 19.32]]
  - waypoints: [[26.06, 9.67], [1.6, 8.51]]
  - waypoints: [[5.2, 2.31], [15.94, 15.98]]
  - waypoints: [[18.57, 12.35], [19.23, 14.72]]
  - waypoints: [[26.65, 1.74], [30.29, 21.29]]
  - waypoints: [[28.85, 21.29], [1.75, 18.76]]
  - waypoints: [[1.29, 11.59], [20.1, 17.43]]
  - waypoints: [[9.86, 2.75], [22.12, 21.33]]
  - waypoints: [[15.72, 14.22], [2.8, 18.48]]
  - waypoints: [[2.05, 16.35], [18.92, 19.94]]
  - waypoints: [[12.52, 21.74], [26.15, 7.67]]
  - waypoints: [[21.73, 10.93], [7.61, 19.96]]
