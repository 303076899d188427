# A doorway, opposite directions: a person comes through the doorway toward the robot.
name: doorway/head_on
world: ../../../worlds/interactions/doorway.yaml
seed: 2911
timeout: 90
robot: {start: [3.0, 4.3], start_yaw: 0.0, goal: [14.0, 4.3]}
agents:
  - waypoints: [[13.0, 4.3], [2.0, 4.3]]
    loop: once
