# Reactive behaviour 'threatening' (README "Pedestrian behaviours"): a person crossing the robot's line
# ahead of it, reacting to the robot as the behaviour says.
name: hall/threatening
world: ../../../worlds/interactions/hall.yaml
seed: 2944
timeout: 90
robot: {start: [1.5, 6.3], start_yaw: 0.0, goal: [15.0, 6.3]}
agents:
  - waypoints: [[9.0, 1.0], [9.0, 11.5]]
    loop: once
    behavior: threatening
