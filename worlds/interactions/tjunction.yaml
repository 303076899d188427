# Interaction suite (issue 29 item 4): a T-junction with blind corners. The main corridor runs
# along x (free x ∈ [0.3, 20.3], y ∈ [0.3, 2.8], 2.5 m wide); a 2.5 m branch leaves it northward
# at x ∈ [8.9, 11.4] up to y = 12.0. The solid blocks beside the branch hide each corridor from
# the other until the junction.
name: tjunction
bounds: {min: [0.0, 0.0], max: [20.6, 12.3]}
resolution: 0.05
walls:
  - rect: {min: [0.0, 0.0], max: [20.6, 0.3]}    # south
  - rect: {min: [0.0, 0.3], max: [0.3, 2.8]}     # west end
  - rect: {min: [20.3, 0.3], max: [20.6, 2.8]}   # east end
  - rect: {min: [0.0, 2.8], max: [8.9, 12.3]}    # block west of the branch
  - rect: {min: [11.4, 2.8], max: [20.6, 12.3]}  # block east of the branch
  - rect: {min: [8.9, 12.0], max: [11.4, 12.3]}  # branch end
free_hints: [[1.0, 1.55], [10.15, 1.55], [19.5, 1.55], [10.15, 11.0]]
