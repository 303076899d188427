# A standing group that must not be cut through: three people talking in an F-formation
# (0.7 m around its centre) on the robot's straight line.
name: hall/standing_group
world: ../../../worlds/interactions/hall.yaml
seed: 2932
timeout: 90
robot: {start: [1.5, 6.3], start_yaw: 0.0, goal: [15.0, 6.3]}
agents:
  - waypoints: [[8.3, 6.3]]
    group: talk
  - waypoints: [[7.6, 5.9]]
    group: talk
  - waypoints: [[8.9, 6.8]]
    group: talk
