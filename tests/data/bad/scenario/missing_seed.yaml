world: ../../../../worlds/empty.yaml
robot:
  start: [3.84, 6.43]
  goal: [25.68, 15.97]
