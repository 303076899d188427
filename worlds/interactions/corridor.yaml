# Interaction suite (issue 29 item 4): a straight corridor, free x ∈ [0.3, 23.7], y ∈ [0.3, 2.8]
# (2.5 m wide, 23.4 m long), closed at both ends.
name: corridor
bounds: {min: [0.0, 0.0], max: [24.0, 3.1]}
resolution: 0.05
walls:
  - rect: {min: [0.0, 0.0], max: [24.0, 0.3]}    # south
  - rect: {min: [0.0, 2.8], max: [24.0, 3.1]}    # north
  - rect: {min: [0.0, 0.3], max: [0.3, 2.8]}     # west
  - rect: {min: [23.7, 0.3], max: [24.0, 2.8]}   # east
free_hints: [[1.0, 1.55], [12.0, 1.55], [23.0, 1.55]]
