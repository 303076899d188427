name: w
bounds: {min: [0.0, 0.0], min: [1.0, 1.0], max: [10.0, 8.0]}
resolution: 0.05
walls:
  - rect: {min: [0.0, 0.0], max: [10.0, 0.5]}
