# Empty world: one 30.3 × 22.95 m room, free interior x ∈ [0.60, 30.90], y ∈ [0.50, 23.45]
# (same coordinates as Arena's map_empty, so its scenario coordinates apply). Walls 0.4–0.6 m.
name: empty
bounds: {min: [0.0, 0.0], max: [31.3, 24.05]}
resolution: 0.05
walls:
  - rect: {min: [0.0, 0.0], max: [31.3, 0.5]}      # south
  - rect: {min: [0.0, 23.45], max: [31.3, 24.05]}  # north
  - rect: {min: [0.0, 0.5], max: [0.6, 23.45]}     # west
  - rect: {min: [30.9, 0.5], max: [31.3, 23.45]}   # east
free_hints: [[1.5, 2.0], [1.5, 22.0], [15.0, 12.0], [30.0, 2.0], [30.0, 22.0]]
