# Hospital floor, 34.6 × 24.6 m (free floor x ∈ [−17.3, 17.3], y ∈ [−12.3, 12.3]), drawn by
# hand after the structure of Arena's `arena_hospital_large` at about 0.5 m detail:
#   - main corridor y ∈ [−6.2, −5.0], free over the whole width;
#   - east corridor x ∈ [14.0, 17.3], free over the whole height;
#   - a second corridor band y ∈ [5.5, 6.4] from the west wall to x = 4.4;
#   - three rows of rooms: top y ∈ [7.2, 12.3], middle y ∈ [−4.6, 5.5], bottom y ∈ [−12.3, −6.6],
#     doorways 0.8–1.2 m (two narrow 0.6 m ones), beds and furniture as solid blocks;
#   - the west of the middle row (x < −4.2) is one large open ward joined to both corridors.
# Interior walls are 0.2 m thick (0.4 m along the main corridor).
name: hospital
bounds: {min: [-17.5, -12.5], max: [17.5, 12.5]}
resolution: 0.05
walls:
  # Outer walls.
  - rect: {min: [-17.5, -12.5], max: [17.5, -12.3]}
  - rect: {min: [-17.5, 12.3], max: [17.5, 12.5]}
  - rect: {min: [-17.5, -12.3], max: [-17.3, 12.3]}
  - rect: {min: [17.3, -12.3], max: [17.5, 12.3]}

  # East corridor wall x ∈ [13.6, 14.0]; openings: main corridor, room M6, room M4, room T6.
  - rect: {min: [13.6, -12.3], max: [14.0, -6.2]}
  - rect: {min: [13.6, -5.0], max: [14.0, -1.0]}
  - rect: {min: [13.6, 0.0], max: [14.0, 3.5]}
  - rect: {min: [13.6, 4.5], max: [14.0, 9.8]}
  - rect: {min: [13.6, 10.8], max: [14.0, 12.3]}

  # Main corridor, north wall (doors: ward 2.0 m and 1.5 m, M1 0.9, M2 0.9, M5 1.0, M6 0.6).
  - rect: {min: [-17.3, -5.0], max: [-13.0, -4.6]}
  - rect: {min: [-11.0, -5.0], max: [-8.0, -4.6]}
  - rect: {min: [-6.5, -5.0], max: [-2.5, -4.6]}
  - rect: {min: [-1.6, -5.0], max: [2.0, -4.6]}
  - rect: {min: [2.9, -5.0], max: [6.0, -4.6]}
  - rect: {min: [7.0, -5.0], max: [11.0, -4.6]}
  - rect: {min: [11.6, -5.0], max: [13.6, -4.6]}
  # Main corridor, south wall (doors: B1 0.8, B2 0.9, B3 1.0, B4 0.6, B5 1.0, B6 1.2).
  - rect: {min: [-17.3, -6.6], max: [-16.2, -6.2]}
  - rect: {min: [-15.4, -6.6], max: [-10.5, -6.2]}
  - rect: {min: [-9.6, -6.6], max: [-5.5, -6.2]}
  - rect: {min: [-4.5, -6.6], max: [-0.5, -6.2]}
  - rect: {min: [0.1, -6.6], max: [4.0, -6.2]}
  - rect: {min: [5.0, -6.6], max: [9.0, -6.2]}
  - rect: {min: [10.2, -6.6], max: [13.6, -6.2]}

  # Top row: wall above the corridor band (doors: T1 2.0 m, T2 1.0, T3 1.0, T4 1.0), room walls.
  - rect: {min: [-17.3, 6.4], max: [-16.0, 7.2]}
  - rect: {min: [-14.0, 6.4], max: [-10.5, 7.2]}
  - rect: {min: [-9.5, 6.4], max: [-6.0, 7.2]}
  - rect: {min: [-5.0, 6.4], max: [0.0, 7.2]}
  - rect: {min: [1.0, 6.4], max: [4.4, 7.2]}
  - rect: {min: [4.6, 7.0], max: [13.6, 7.4]}
  - rect: {min: [-12.6, 7.2], max: [-12.4, 12.3]}
  - rect: {min: [-7.1, 7.2], max: [-6.9, 12.3]}
  - rect: {min: [-1.1, 7.2], max: [-0.9, 12.3]}
  - rect: {min: [8.9, 7.4], max: [9.1, 8.0]}     # T5 | T6, door y ∈ [8.0, 9.0]
  - rect: {min: [8.9, 9.0], max: [9.1, 12.3]}

  # Middle row. Wall between the band and M1/M2 (door to M2), the ward | M1 wall (door),
  # M1 | M2, the east block (M3..M6) with its west wall (door from the band into M3).
  - rect: {min: [-4.2, 5.0], max: [1.5, 5.5]}
  - rect: {min: [2.5, 5.0], max: [4.4, 5.5]}
  - rect: {min: [-4.2, -4.6], max: [-4.0, 2.0]}
  - rect: {min: [-4.2, 3.0], max: [-4.0, 5.0]}
  - rect: {min: [0.4, -4.6], max: [0.6, 5.0]}
  - rect: {min: [4.4, -4.6], max: [4.6, 5.6]}
  - rect: {min: [4.4, 6.4], max: [4.6, 12.3]}
  - rect: {min: [8.9, -4.6], max: [9.1, 7.0]}
  - rect: {min: [4.6, 1.0], max: [6.5, 1.2]}     # M3 / M5, door x ∈ [6.5, 7.5]
  - rect: {min: [7.5, 1.0], max: [8.9, 1.2]}
  - rect: {min: [9.1, 1.0], max: [13.6, 1.2]}    # M4 / M6

  # Bottom row room walls (B4 | B5 has a door y ∈ [−9.5, −8.7]).
  - rect: {min: [-12.6, -12.3], max: [-12.4, -6.6]}
  - rect: {min: [-7.6, -12.3], max: [-7.4, -6.6]}
  - rect: {min: [-3.1, -12.3], max: [-2.9, -6.6]}
  - rect: {min: [1.9, -12.3], max: [2.1, -9.5]}
  - rect: {min: [1.9, -8.7], max: [2.1, -6.6]}
  - rect: {min: [6.9, -12.3], max: [7.1, -6.6]}

  # Beds and furniture.
  - rect: {min: [-17.1, 8.3], max: [-15.3, 9.2]}     # T1 ward
  - rect: {min: [-17.1, 9.9], max: [-15.5, 10.5]}
  - rect: {min: [-12.2, 10.0], max: [-11.2, 12.1]}   # T2
  - rect: {min: [-3.0, 10.0], max: [-2.0, 12.1]}     # T3
  - rect: {min: [3.0, 10.0], max: [4.2, 12.1]}       # T4
  - rect: {min: [4.8, 10.0], max: [5.8, 12.1]}       # T5
  - rect: {min: [10.0, 11.2], max: [12.0, 12.1]}     # T6
  - rect: {min: [-16.5, 2.5], max: [-14.5, 3.5]}     # middle ward beds
  - rect: {min: [-16.5, 0.0], max: [-14.5, 1.0]}
  - rect: {min: [-16.5, -2.5], max: [-14.5, -1.5]}
  - rect: {min: [-10.5, 0.5], max: [-7.0, 3.5]}      # nurses' station
  - rect: {min: [-12.0, -3.0], max: [-10.5, -2.0]}   # cabinet
  - rect: {min: [-0.8, 2.5], max: [0.3, 4.8]}        # M1
  - rect: {min: [3.2, 2.5], max: [4.2, 4.8]}         # M2
  - rect: {min: [7.8, 4.5], max: [8.8, 6.8]}         # M3
  - rect: {min: [9.2, 4.5], max: [10.2, 6.8]}        # M4
  - rect: {min: [7.8, -3.0], max: [8.8, -0.8]}       # M5
  - rect: {min: [9.2, -3.5], max: [10.2, -1.5]}      # M6
  - rect: {min: [-17.1, -10.5], max: [-15.9, -8.5]}  # B1 ward
  - rect: {min: [-12.2, -12.1], max: [-11.2, -10.1]} # B2
  - rect: {min: [-7.2, -12.1], max: [-6.2, -10.1]}   # B3
  - rect: {min: [0.8, -12.1], max: [1.8, -10.5]}     # B4
  - rect: {min: [5.8, -12.1], max: [6.8, -10.1]}     # B5
  - rect: {min: [12.3, -12.1], max: [13.4, -10.1]}   # B6
free_hints:
  - [15.6, -11.0]
  - [-15.5, -7.8]
  - [8.32, -9.83]
  - [-10.3, -10.0]
  - [-2.2, -10.5]
  - [-14.9, 11.0]
  - [6.85, 11.4]
  - [-5.31, 10.4]
  - [15.6, 10.6]
  - [0.357, 11.0]
  - [0.0, -5.6]
  - [-10.0, 6.0]
