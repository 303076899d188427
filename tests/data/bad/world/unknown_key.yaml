name: w
bounds: {min: [0.0, 0.0], max: [40.0, 30.0]}
resolution: 0.05
walls:
  - rect: {min: [0.0, 0.0], max: [10.0, 0.5]}
colour: red
