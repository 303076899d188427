name: w
bounds: {min: [10.0, 8.0], max: [0.0, 0.0]}
resolution: 0.05
walls:
  - rect: {min: [0.0, 0.0], max: [10.0, 0.5]}
