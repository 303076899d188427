# dgap scenario; format in scenarios/README.md
name: empty_19
world: ../../worlds/empty.yaml
seed: 10071515145290247935
timeout: 300
robot:
  start: [1.59, 21.83]
  start_yaw: 0
  goal: [28.23, 8.27]
agents:
  - waypoints: [[16.55, 21.47], [18.86, 21.57]]
  - waypoints: [[16.44, 19.29], [30.11, 19.66]]
  - waypoints: [[3.29, 4.35], [8.18, 4.61]]
  - waypoints: [[18.17, 3.84], [22.5, 20.09]]
  - waypoints: [[10.33, 16.89], [16.59, 10.58]]
  - waypoints: [[2, 5.63], [28.19, 19.26]]
  - waypoints: [[11, 9.41], [5.14, 8.37]]
  - waypoints: [[30.06, 3.55], [17.29, 10.75]]
  - waypoints: [[25.25, 3.39], [3.25, 21.69]]
  - waypoints: [[21.39, 7.9], [19.55, 17.34]]
  - waypoints: [[12.6, 16.6], [21.22, 22.89]]
  - waypoints: [[15.79, 12.33], [7.08, 19.34]]
  - waypoints: [[4.51, 5.92], [27.18, 13.29]]
  - waypoints: [[17.58, 11.03], [6.64, 20.56]]
  - waypoints: [[10.84, 13.54], [3.76, 2.95]]
