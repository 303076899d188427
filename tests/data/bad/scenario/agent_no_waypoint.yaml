world: ../../../../worlds/empty.yaml
seed: 1
timeout: 300
robot:
  start: [3.84, 6.43]
  goal: [25.68, 15.97]
agents:
  - waypoints: []
