# A doorway, same direction: a person walks through the doorway just ahead of the robot
# and across its path beyond it.
name: doorway/same_direction
world: ../../../worlds/interactions/doorway.yaml
seed: 2912
timeout: 90
robot: {start: [2.0, 4.3], start_yaw: 0.0, goal: [14.0, 4.3]}
agents:
  - waypoints: [[5.0, 5.5], [8.45, 4.3], [12.0, 7.0]]
    loop: once
