name: w
bounds: {min: [0.0, 0.0], max: [40.0, 30.0]}
resolution: 0.05
walls:
  - rect: {min: [5.0, 5.0], max: [4.0, 6.0]}
