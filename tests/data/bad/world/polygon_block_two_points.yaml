name: w
bounds: {min: [0.0, 0.0], max: [40.0, 30.0]}
resolution: 0.05
walls:
  - polygon:
      - [1, 1]
      - [2, 2]
