# Being overtaken: a runner (1.6 m/s) starts behind the robot, same direction.
name: corridor/overtaken
world: ../../../worlds/interactions/corridor.yaml
seed: 2904
timeout: 90
robot: {start: [4.0, 1.55], start_yaw: 0.0, goal: [20.5, 1.55]}
agents:
  - waypoints: [[1.0, 1.55], [23.2, 1.55]]
    loop: once
    speed: 1.6
