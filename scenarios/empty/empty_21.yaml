# dgap scenario; format in scenarios/README.md
name: empty_21
world: ../../worlds/empty.yaml
seed: 8635554471664751683
timeout: 300
robot:
  start: [26.86, 2.69]
  start_yaw: 0
  goal: [26.57, 21.65]
agents:
  - waypoints: [[4.93, 22.19], [25.89, 12.31]]
  - waypoints: [[26.97, 18.76], [22.5, 3.26]]
  - waypoints: [[27.12, 17.97], [14.2, 21.04]]
  - waypoints: [[6.23, 16.35], [21.01, 9.42]]
  - waypoints: [[22.05, 11.6], [25.95, 1.11]]
  - waypoints: [[15.37, 10.53], [13.21, 7.69]]
  - waypoints: [[21.9, 0.96], [28.79, 16.6]]
  - waypoints: [[8.1, 5.91], [3.03, 17.82]]
  - waypoints: [[18.66, 20.95], [20.45, 16.13]]
  - waypoints: [[30.16, 5.62], [21.23, 18.86]]
  - waypoints: [[3.19, 10.59], [29.1, 6.58]]
  - waypoints: [[24.62, 18.01], [14.16, 10.24]]
  - waypoints: [[26.36, 17.73], [12.16, 7.07]]
  - waypoints: [[12.58, 1.57], [10.86, 13.61]]
  - waypoints: [[29.03, 14.33], [5.1, 3.88]]
