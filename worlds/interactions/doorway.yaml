# Interaction suite (issue 29 item 4): two 8 × 8 m rooms joined by a 1.2 m doorway in a 0.3 m
# wall. West room x ∈ [0.3, 8.3], east room x ∈ [8.6, 16.6], y ∈ [0.3, 8.3]; the doorway spans
# y ∈ [3.7, 4.9] at x ∈ [8.3, 8.6].
name: doorway
bounds: {min: [0.0, 0.0], max: [16.9, 8.6]}
resolution: 0.05
walls:
  - rect: {min: [0.0, 0.0], max: [16.9, 0.3]}    # south
  - rect: {min: [0.0, 8.3], max: [16.9, 8.6]}    # north
  - rect: {min: [0.0, 0.3], max: [0.3, 8.3]}     # west
  - rect: {min: [16.6, 0.3], max: [16.9, 8.3]}   # east
  - rect: {min: [8.3, 0.3], max: [8.6, 3.7]}     # partition, below the doorway
  - rect: {min: [8.3, 4.9], max: [8.6, 8.3]}     # partition, above the doorway
free_hints: [[2.0, 4.3], [8.45, 4.3], [15.0, 4.3]]
