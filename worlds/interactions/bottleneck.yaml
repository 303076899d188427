# Interaction suite (issue 29 item 4): a 20 × 8 m room split by a 0.5 m wall with one 1.2 m
# opening (y ∈ [3.7, 4.9] at x ∈ [10.0, 10.5]); free x ∈ [0.3, 20.3], y ∈ [0.3, 8.3].
name: bottleneck
bounds: {min: [0.0, 0.0], max: [20.6, 8.6]}
resolution: 0.05
walls:
  - rect: {min: [0.0, 0.0], max: [20.6, 0.3]}    # south
  - rect: {min: [0.0, 8.3], max: [20.6, 8.6]}    # north
  - rect: {min: [0.0, 0.3], max: [0.3, 8.3]}     # west
  - rect: {min: [20.3, 0.3], max: [20.6, 8.3]}   # east
  - rect: {min: [10.0, 0.3], max: [10.5, 3.7]}   # split, below the opening
  - rect: {min: [10.0, 4.9], max: [10.5, 8.3]}   # split, above the opening
free_hints: [[2.0, 4.3], [10.25, 4.3], [19.0, 4.3]]
