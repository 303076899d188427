# A queue at the doorway: four people wait their turn (3 s apart) to pass west to east,
# the robot comes the other way.
name: doorway/queue
world: ../../../worlds/interactions/doorway.yaml
seed: 2913
timeout: 90
robot: {start: [14.0, 4.3], start_yaw: 0.0, goal: [2.0, 4.3]}
agents:
  - waypoints: [{at: [7.3, 4.3], wait: 2}, [10.0, 4.3], [14.0, 6.5]]
    loop: once
  - waypoints: [{at: [6.5, 4.3], wait: 5}, [10.0, 4.3], [14.0, 5.5]]
    loop: once
  - waypoints: [{at: [5.7, 4.3], wait: 8}, [10.0, 4.3], [14.0, 3.5]]
    loop: once
  - waypoints: [{at: [4.9, 4.3], wait: 11}, [10.0, 4.3], [14.0, 2.5]]
    loop: once
