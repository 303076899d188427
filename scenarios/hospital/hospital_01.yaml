# dgap scenario; format in scenarios/README.md
name: hospital_01
world: ../../worlds/hospital.yaml
seed: 12880678840887075191
timeout: 300
robot:
  start: [14.8, -10.92]
  start_yaw: 0
  goal: [-9.1, 9.31]
agents:
  - waypoints: [[-4.65, -0.83], [-9.53, -1.9]]
  - waypoints: [[15.63, -4.89], [15.39, 5.15]]
  - waypoints: [[5.86, 5.88], [6.59, 1.8]]
  - waypoints: [[16.08, 8.78], [16.01, -9.94]]
  - waypoints: [[15.24, -1.37], [16.17, 4.96]]
  - waypoints: [[15.16, 6.96], [15.9, -11.45]]
  - waypoints: [[-2.06, 8.26], [-5.39, 7.99]]
  - waypoints: [[-11.68, 1.04], [-8.33, -2.16]]
  - waypoints: [[10.36, 4.04], [9.81, 2.02]]
  - waypoints: [[11.29, -9.9], [8.84, -10.86]]
  - waypoints: [[-12.94, 0.44], [-15.09, 6.82]]
  - waypoints: [[16.86, -1.69], [15.83, -4.85]]
  - waypoints: [[-7.7, -4.23], [-5.13, -2.39]]
  - waypoints: [[-15.31, 7.04], [-13.69, 10.65]]
  - waypoints: [[-10.71, -1.12], [-6.43, -0.37]]
