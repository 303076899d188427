# dgap scenario; format in scenarios/README.md
name: factory_06
world: ../../worlds/factory.yaml
seed: 7087927330962219517
timeout: 300
robot:
  start: [19.5, 0.98]
  start_yaw: 0
  goal: [-2.63, -3.86]
agents:
  - waypoints: [[7.41, 4.9], [3.1, 4.11]]
  - waypoints: [[22.91, -2.16], [24.6, -3.81]]
  - waypoints: [[23.01, 3.23], [18.73, 4.84]]
  - waypoints: [[-0.41, -8.49], [-0.2, -3.38]]
  - waypoints: [[19.44, 6.58], [26.79, 3.06]]
  - waypoints: [[7.19, -1.96], [13.12, 3.05]]
  - waypoints: [[1.19, -6.86], [-8.47, -1.79]]
  - waypoints: [[15.65, 4.53], [6.96, -0.86]]
  - waypoints: [[28.08, -6.11], [27.79, -8.55]]
  - waypoints: [[22.96, -0.63], [21.07, -2.8]]
  - waypoints: [[12.22, 4.69], [9.64, 1.07]]
  - waypoints: [[9.89, 1.42], [8.99, 3.32]]
  - waypoints: [[12.64, 2.68], [4.8, 5.52]]
  - waypoints: [[9.38, -2.53], [11.92, 7.99]]
  - waypoints: [[18.72, 4.29], [-4, 3.64]]
