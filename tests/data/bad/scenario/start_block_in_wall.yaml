world: ../../../../worlds/empty.yaml
seed: 1
timeout: 300
robot:
  start:
    - 0.0
    - 5.25
  goal: [25.68, 15.97]
