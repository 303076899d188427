# A walking group of three approaching head-on (group forces, one route); it stops in an
# F-formation at its end.
name: corridor/walking_group
world: ../../../worlds/interactions/corridor.yaml
seed: 2906
timeout: 90
robot: {start: [1.5, 1.55], start_yaw: 0.0, goal: [22.5, 1.55]}
agents:
  - waypoints: [[21.5, 1.55], [3.0, 1.55]]
    loop: once
    group: g
  - waypoints: [[22.3, 0.9]]
    group: g
  - waypoints: [[22.3, 2.2]]
    group: g
