world: ../../../../worlds/empty.yaml
seed: 1
timeout: 300
robot:
  start: ["14.96", 7.05]
  goal: [25.68, 15.97]
