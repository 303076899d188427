# dgap scenario; format in scenarios/README.md
name: hospital_03
world: ../../worlds/hospital.yaml
seed: 4454391740435665690
timeout: 300
robot:
  start: [-11.12, -3.94]
  start_yaw: 0
  goal: [12.83, 2.39]
agents:
  - waypoints: [[16.27, 8.43], [14.74, 4.95]]
  - waypoints: [[2.27, 3.5], [2.52, -2.38]]
  - waypoints: [[15.07, 0.35], [15.66, -8.54]]
  - waypoints: [[-9.07, -0.08], [-5.02, -2.8]]
  - waypoints: [[15.33, -5.68], [16.47, 2.94]]
  - waypoints: [[-7.93, 11.23], [-11.22, 8.89]]
  - waypoints: [[14.76, -2.78], [15.78, -9.02]]
  - waypoints: [[15.8, 7.81], [14.53, 2.37]]
  - waypoints: [[-0.26, -3.09], [-0.85, 1.29]]
  - waypoints: [[-13.11, 8.95], [-16.06, 11.5]]
  - waypoints: [[14.86, 9.48], [16.25, 6.01]]
  - waypoints: [[-14.2, -0.56], [-11.67, 3.28]]
  - waypoints: [[-6.97, -1.48], [-4.69, -0.7]]
  - waypoints: [[-1.75, 3.89], [-4.92, 1.98]]
  - waypoints: [[-5.12, 3.95], [-6.25, 11.73]]
