# dgap scenario; format in scenarios/README.md
name: hospital_04
world: ../../worlds/hospital.yaml
seed: 8100209503295373697
timeout: 300
robot:
  start: [-14.45, -11.38]
  start_yaw: 0
  goal: [9.12, -7.63]
agents:
  - waypoints: [[12.49, 6], [11.52, 3.58]]
  - waypoints: [[15.67, -0.98], [16.22, 7.48]]
  - waypoints: [[-11.8, -1.08], [-14.78, 6.5]]
  - waypoints: [[15, 6.2], [14.79, -1.2]]
  - waypoints: [[-13.03, -0.31], [-11.51, 2.26]]
  - waypoints: [[12.08, 3.25], [11.1, 5.84]]
  - waypoints: [[8.4, 11.09], [7.2, 9.21]]
  - waypoints: [[-5.95, -3], [-13.59, 0.34]]
  - waypoints: [[-15.11, 6.23], [-10.79, -0.31]]
  - waypoints: [[-6.26, 4.72], [-12.35, 5.83]]
  - waypoints: [[-11.59, 3.55], [-12.71, -2.99]]
  - waypoints: [[15.32, -11.02], [14.98, -4.1]]
  - waypoints: [[-15.49, 5.61], [-11.14, 3.57]]
  - waypoints: [[-12.59, 2.08], [-15.39, 5.72]]
  - waypoints: [[-5.92, -0.1], [-5.22, 4.79]]
