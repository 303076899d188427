# dgap scenario; format in scenarios/README.md
name: hospital_14
world: ../../worlds/hospital.yaml
seed: 7537474746931139595
timeout: 300
robot:
  start: [-3.15, 8.66]
  start_yaw: 0
  goal: [3.56, -8.86]
agents:
  - waypoints: [[-5.43, -1.36], [-6.28, 3.85]]
  - waypoints: [[-5.72, 4.07], [-12.96, 5.53]]
  - waypoints: [[13.05, -9.51], [10.24, -9.59]]
  - waypoints: [[15, 3.36], [16.6, -1.82]]
  - waypoints: [[-12.46, -0.12], [-13.55, 5.46]]
  - waypoints: [[5.19, -3.74], [7.42, -3.51]]
  - waypoints: [[15.36, 0.86], [16.8, -3.22]]
  - waypoints: [[7.08, 5.41], [7.71, 2.34]]
  - waypoints: [[6.52, 10.89], [6.97, 8.21]]
  - waypoints: [[15.84, 4.4], [10.94, 3.36]]
  - waypoints: [[-10.79, 5.87], [-12.79, -3.94]]
  - waypoints: [[-5.74, 2.76], [-4.85, 5.28]]
  - waypoints: [[0.11, -10.41], [-1.5, -7.61]]
  - waypoints: [[-1.97, 2.68], [-2.54, -3.26]]
  - waypoints: [[-2.07, 0.39], [-3.46, 2.12]]
