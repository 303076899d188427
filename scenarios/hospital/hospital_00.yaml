# dgap scenario; format in scenarios/README.md
name: hospital_00
world: ../../worlds/hospital.yaml
seed: 15418529756718296098
timeout: 300
robot:
  start: [14.96, 7.05]
  start_yaw: 0
  goal: [-14.67, -9.56]
agents:
  - waypoints: [[11.07, -1.4], [13.14, -3.11]]
  - waypoints: [[12.25, 5.88], [9.64, 3.3]]
  - waypoints: [[-8.78, -0.86], [-6.12, -3.3]]
  - waypoints: [[-7.66, -1.78], [-7.73, -4.25]]
  - waypoints: [[-4.9, 11.61], [-2.84, 8.53]]
  - waypoints: [[-13.47, -3.58], [-12.57, -1.05]]
  - waypoints: [[16.06, -1.48], [16.54, -8.02]]
  - waypoints: [[-5.47, 10.08], [-5.19, 7.93]]
  - waypoints: [[-13.68, -0.13], [-12.1, 1.13]]
  - waypoints: [[15.34, -8.31], [14.78, -11.08]]
  - waypoints: [[16.03, -7.81], [15.97, 3.99]]
  - waypoints: [[-0.67, -9.21], [-1.31, -11.31]]
  - waypoints: [[14.89, -5.84], [-6.53, -5.45]]
  - waypoints: [[-9.78, -5.57], [12.17, -5.61]]
  - waypoints: [[7.98, -7.28], [8.84, -10.43]]
