# A bottleneck: three people come through the 1.2 m opening toward the robot, 2 s apart.
name: bottleneck/opposite_flow
world: ../../../worlds/interactions/bottleneck.yaml
seed: 2951
timeout: 90
robot: {start: [2.0, 4.3], start_yaw: 0.0, goal: [19.0, 4.3]}
agents:
  - waypoints: [{at: [14.0, 4.3], wait: 0.5}, [1.0, 4.3]]
    loop: once
  - waypoints: [{at: [15.0, 5.0], wait: 2}, [1.0, 4.8]]
    loop: once
  - waypoints: [{at: [16.0, 3.6], wait: 4}, [1.0, 3.8]]
    loop: once
