# dgap scenario; format in scenarios/README.md
name: hospital_20
world: ../../worlds/hospital.yaml
seed: 18050593002683079936
timeout: 300
robot:
  start: [15.07, 8.39]
  start_yaw: 0
  goal: [-14.24, -10.77]
agents:
  - waypoints: [[6.16, -7.01], [3.16, -9.16]]
  - waypoints: [[16.16, -8.16], [14.43, -2.3]]
  - waypoints: [[16.88, -2.68], [15.32, 9.94]]
  - waypoints: [[-14.48, 4.43], [-11.84, 4.89]]
  - waypoints: [[5.24, -3.9], [5.62, -0.39]]
  - waypoints: [[0.4, -10.91], [-0.87, -8.62]]
  - waypoints: [[10.52, 0.44], [13.41, -0.37]]
  - waypoints: [[-11.62, 3.81], [-9.61, 4.12]]
  - waypoints: [[-14.34, 5.47], [-9.36, -1.86]]
  - waypoints: [[3.8, -1.83], [2.32, 1.06]]
  - waypoints: [[11.45, -0.11], [12.44, -2.54]]
  - waypoints: [[-13.99, -11.51], [-13.43, -8.44]]
  - waypoints: [[-1.18, -1.05], [-2.27, 1.56]]
  - waypoints: [[-9.59, -7.83], [-10.37, -11.36]]
  - waypoints: [[-5.25, 2.34], [-7.46, -5.79]]
