# dgap scenario; format in scenarios/README.md
name: hospital_08
world: ../../worlds/hospital.yaml
seed: 9244283769971763688
timeout: 300
robot:
  start: [-16.12, -11.46]
  start_yaw: 0
  goal: [14.38, 10.52]
agents:
  - waypoints: [[16.44, -0.5], [10.71, -0.64]]
  - waypoints: [[1.8, -3.5], [2.94, 1.04]]
  - waypoints: [[16.19, 11.16], [16.07, -6.38]]
  - waypoints: [[15.47, -9.13], [16.77, -0.46]]
  - waypoints: [[14.75, -0.82], [14.99, 5]]
  - waypoints: [[2.21, 5.91], [-11.74, 5.99]]
  - waypoints: [[7.24, -3.87], [5.29, -0.55]]
  - waypoints: [[-5.84, 5.13], [-13.77, 4.63]]
  - waypoints: [[14.67, 6.56], [15.95, 1.39]]
  - waypoints: [[11.96, -9.29], [8.05, -10.43]]
  - waypoints: [[-12.08, 1.89], [-13.96, 4.16]]
  - waypoints: [[15.44, 11], [16.47, -0.2]]
  - waypoints: [[16.02, -8.69], [15.16, 7.25]]
  - waypoints: [[-12.3, 0.57], [-15.52, 6.37]]
  - waypoints: [[6.13, 9.75], [7.21, 11.53]]
