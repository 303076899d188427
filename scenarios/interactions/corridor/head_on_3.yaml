# Head-on, three people side by side across the 2.5 m corridor.
name: corridor/head_on_3
world: ../../../worlds/interactions/corridor.yaml
seed: 2902
timeout: 90
robot: {start: [1.5, 1.55], start_yaw: 0.0, goal: [22.5, 1.55]}
agents:
  - waypoints: [[21.5, 0.85], [1.0, 0.85]]
    loop: once
  - waypoints: [[22.5, 1.55], [1.0, 1.55]]
    loop: once
  - waypoints: [[21.5, 2.25], [1.0, 2.25]]
    loop: once
