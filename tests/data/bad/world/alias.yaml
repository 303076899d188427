name: w
bounds: {min: &p [0.0, 0.0], max: [10.0, 8.0]}
resolution: 0.05
walls:
  - segment: [*p, [1, 1]]
