# Overtaking: a slow walker (0.3 m/s) ahead of the robot, same direction.
name: corridor/overtaking
world: ../../../worlds/interactions/corridor.yaml
seed: 2903
timeout: 90
robot: {start: [1.5, 1.55], start_yaw: 0.0, goal: [20.5, 1.55]}
agents:
  - waypoints: [[5.0, 1.55], [23.2, 1.55]]
    loop: once
    speed: 0.3
