# Interaction suite (issue 29 item 4): an open 16 × 12 m hall, free x ∈ [0.3, 16.3],
# y ∈ [0.3, 12.3].
name: hall
bounds: {min: [0.0, 0.0], max: [16.6, 12.6]}
resolution: 0.05
walls:
  - rect: {min: [0.0, 0.0], max: [16.6, 0.3]}    # south
  - rect: {min: [0.0, 12.3], max: [16.6, 12.6]}  # north
  - rect: {min: [0.0, 0.3], max: [0.3, 12.3]}    # west
  - rect: {min: [16.3, 0.3], max: [16.6, 12.3]}  # east
free_hints: [[1.0, 1.0], [8.3, 6.3], [15.5, 11.5]]
