# A blind corner: the robot turns from the main corridor into the branch while a person
# comes down the branch.
name: tjunction/blind_corner
world: ../../../worlds/interactions/tjunction.yaml
seed: 2922
timeout: 90
robot: {start: [1.5, 1.55], start_yaw: 0.0, goal: [10.15, 11.0]}
agents:
  - waypoints: [[10.15, 11.3], [10.15, 1.55], [19.5, 1.55]]
    loop: once
