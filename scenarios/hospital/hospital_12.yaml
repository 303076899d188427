# dgap scenario; format in scenarios/README.md
name: hospital_12
world: ../../worlds/hospital.yaml
seed: 4835270760492494889
timeout: 300
robot:
  start: [-7.11, -2.46]
  start_yaw: 0
  goal: [15.28, -2.98]
agents:
  - waypoints: [[-10.25, 10.78], [-9.92, 4.22]]
  - waypoints: [[1.53, -1.41], [2.37, 2.26]]
  - waypoints: [[-5.12, -4.05], [-10.14, -1.66]]
  - waypoints: [[-5.34, 2.87], [-5.82, 11.1]]
  - waypoints: [[-3.35, 3.98], [-0.7, -1]]
  - waypoints: [[15.13, 9.26], [16.66, -4.41]]
  - waypoints: [[-8.15, 10.51], [-10.37, 10.07]]
  - waypoints: [[15.19, -11.53], [14.41, 10.36]]
  - waypoints: [[16.27, 7.44], [14.69, -0.89]]
  - waypoints: [[-12.12, 5.14], [-7.61, 5.61]]
  - waypoints: [[16.54, -2.2], [15.09, -5.4]]
  - waypoints: [[14.46, 10.99], [14.95, 2]]
  - waypoints: [[15.42, -0.66], [15.88, 2.12]]
  - waypoints: [[-10.42, -0.31], [-13.89, -2.54]]
  - waypoints: [[-11.77, -5.65], [-13.26, -0.04]]
