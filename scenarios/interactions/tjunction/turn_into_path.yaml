# A person who turns into the robot's path: comes down the blind branch and turns toward
# the robot along the main corridor.
name: tjunction/turn_into_path
world: ../../../worlds/interactions/tjunction.yaml
seed: 2921
timeout: 90
robot: {start: [1.5, 1.55], start_yaw: 0.0, goal: [19.5, 1.55]}
agents:
  - waypoints: [[10.15, 10.0], [10.15, 1.55], [1.0, 1.55]]
    loop: once
