# dgap scenario; format in scenarios/README.md
name: hospital_06
world: ../../worlds/hospital.yaml
seed: 7087927330962219517
timeout: 300
robot:
  start: [-14.2, 5.71]
  start_yaw: 0
  goal: [8.08, 1.61]
agents:
  - waypoints: [[-8.81, -8.27], [-11.79, -9.13]]
  - waypoints: [[-6.33, 4.71], [-5.91, -3.48]]
  - waypoints: [[-7.81, -0.52], [-12.49, -0.14]]
  - waypoints: [[4.85, -8.51], [5.21, -10.77]]
  - waypoints: [[-5.59, 1.71], [-7.47, -1.06]]
  - waypoints: [[-10.52, -10.55], [-8.96, -7.96]]
  - waypoints: [[15.8, -7.76], [15.54, -10.73]]
  - waypoints: [[5.4, -9.81], [-2.47, -8.19]]
  - waypoints: [[11.03, -10.36], [8.51, -9.95]]
  - waypoints: [[15.28, 3.84], [10.33, 3.92]]
  - waypoints: [[-7.05, -4.75], [-6.05, 3.88]]
  - waypoints: [[14.45, 1.42], [16.16, -11.73]]
  - waypoints: [[-14.49, -3.51], [-10.26, -3.91]]
  - waypoints: [[12.65, -2.87], [12.99, -0.02]]
  - waypoints: [[-3.01, -0.25], [-0.78, 0.5]]
