# Perpendicular crossing flow: five people cross the robot's line south to north and back.
name: hall/crossing_flow
world: ../../../worlds/interactions/hall.yaml
seed: 2931
timeout: 90
robot: {start: [1.5, 6.3], start_yaw: 0.0, goal: [15.0, 6.3]}
agents:
  - waypoints: [[4.0, 1.0], [4.0, 11.5]]
  - waypoints: [[6.0, 1.8], [6.0, 11.5]]
  - waypoints: [[8.0, 2.6], [8.0, 11.5]]
  - waypoints: [[10.0, 3.4000000000000004], [10.0, 11.5]]
  - waypoints: [[12.0, 4.2], [12.0, 11.5]]
