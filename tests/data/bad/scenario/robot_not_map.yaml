world: ../../../../worlds/empty.yaml
seed: 1
robot: [1, 2]
