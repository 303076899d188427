# Head-on, one person: walks the corridor's centre line toward the robot.
name: corridor/head_on_1
world: ../../../worlds/interactions/corridor.yaml
seed: 2901
timeout: 90
robot: {start: [1.5, 1.55], start_yaw: 0.0, goal: [22.5, 1.55]}
agents:
  - waypoints: [[22.5, 1.55], [1.0, 1.55]]
    loop: once
