world: ../../../../worlds/empty.yaml
seed: 1
timeout: 300
robot:
  start: [3.84, 6.43]
  start_yaw: north
  goal: [25.68, 15.97]
