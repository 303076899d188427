world: ../../../../worlds/empty.yaml
seed: [1, 2
