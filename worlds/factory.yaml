# Factory hall, 38.7 × 19.4 m (x ∈ [−9.0, 29.7], y ∈ [−9.5, 9.9]), drawn by hand after the
# structure of Arena's `factory` map at about 0.5 m detail: two long open aisles (y ≈ 0 and
# y ≈ 3.5) over the whole length, rack rows at y ≈ −1.5 (west) and y ≈ 2.2 (east), shelving
# alcoves at the top centre, an office pocket top-left, three ~1 m bays at the bottom and a
# machinery block bottom-right.
name: factory
bounds: {min: [-9.5, -10.0], max: [30.0, 10.5]}
resolution: 0.05
walls:
  # Outer wall (zero thickness), clockwise from the office's top-left corner.
  - polyline: [[-9.0, 8.5], [-6.5, 8.5], [-6.5, 8.0], [1.0, 8.0], [1.0, 6.5], [5.0, 6.5],
               [5.0, 7.0], [9.5, 7.0], [9.5, 8.0], [10.0, 8.0], [10.0, 9.9], [21.0, 9.9],
               [21.0, 7.0], [29.7, 7.0], [29.7, -9.5], [-1.5, -9.5], [-1.5, -6.0],
               [-9.0, -6.0]]
    closed: true

  # Top-left: enclosed rack block east of the office pocket; posts along the upper aisle.
  - rect: {min: [-7.0, 6.0], max: [0.0, 8.0]}
  - rect: {min: [1.0, 4.8], max: [1.8, 5.8]}
  - rect: {min: [8.5, 4.8], max: [9.5, 6.0]}
  # Top centre: shelving alcove (two shelf rows) and the thick wall to the store room east of it.
  - rect: {min: [12.5, 6.0], max: [13.5, 9.9]}
  - rect: {min: [14.5, 6.0], max: [15.5, 9.9]}
  - rect: {min: [16.8, 4.8], max: [17.8, 9.9]}

  # Between the aisles (y ≈ 1 … 3): west block, posts, two hollow pillars, east rack row.
  - rect: {min: [-9.0, 1.3], max: [-4.5, 3.7]}
  - rect: {min: [-3.0, 0.8], max: [-0.8, 2.2]}
  - rect: {min: [-3.5, 2.2], max: [-2.5, 3.2]}
  - rect: {min: [1.0, 1.3], max: [2.0, 2.3]}
  - rect: {min: [3.4, 0.8], max: [4.9, 3.2]}
  - rect: {min: [5.6, 0.8], max: [7.1, 3.2]}
  - rect: {min: [15.5, 1.8], max: [16.5, 3.2]}
  - rect: {min: [20.0, 1.8], max: [21.0, 3.2]}
  - rect: {min: [24.5, 1.8], max: [25.5, 3.2]}
  - rect: {min: [17.0, 1.8], max: [17.4, 2.3]}
  - rect: {min: [18.0, 1.8], max: [18.4, 2.3]}
  - rect: {min: [19.0, 1.8], max: [19.4, 2.3]}
  - rect: {min: [21.5, 1.8], max: [21.9, 2.3]}
  - rect: {min: [22.5, 1.8], max: [22.9, 2.3]}
  - rect: {min: [23.5, 1.8], max: [23.9, 2.3]}
  - rect: {min: [26.0, 1.8], max: [26.4, 2.3]}
  - rect: {min: [27.0, 1.8], max: [27.4, 2.3]}

  # Below the y ≈ 0 aisle: west rack row of small columns, racks, pillars, machinery.
  - rect: {min: [-5.5, -1.6], max: [-5.1, -0.9]}
  - rect: {min: [-4.6, -2.2], max: [-3.6, -0.9]}
  - rect: {min: [-2.5, -1.6], max: [-2.1, -0.9]}
  - rect: {min: [-1.5, -1.6], max: [-1.1, -0.9]}
  - rect: {min: [-0.5, -2.2], max: [1.0, -0.4]}
  - rect: {min: [1.5, -1.6], max: [1.9, -0.9]}
  - rect: {min: [2.5, -1.6], max: [2.9, -0.9]}
  - rect: {min: [3.5, -1.6], max: [3.9, -0.9]}
  - rect: {min: [4.5, -2.2], max: [5.5, -0.9]}
  - rect: {min: [2.0, -3.7], max: [3.0, -2.8]}
  - rect: {min: [12.0, -2.7], max: [13.5, -0.3]}
  - rect: {min: [14.0, -2.7], max: [15.5, -0.3]}
  - rect: {min: [17.0, -1.2], max: [19.0, -0.3]}
  - rect: {min: [19.5, -1.2], max: [19.9, -0.3]}
  - rect: {min: [24.5, -2.7], max: [29.7, -0.3]}
  - rect: {min: [12.5, -5.2], max: [14.5, -3.7]}
  - rect: {min: [16.0, -4.7], max: [17.0, -3.7]}
  - rect: {min: [-7.5, -6.0], max: [-5.5, -5.3]}

  # Bottom: a wide bay (x −1.5 … 2), three ~1 m bays between solid racks, an open store, and
  # the machinery block with a service lane around it.
  - rect: {min: [2.0, -9.5], max: [2.8, -4.8]}
  - rect: {min: [3.8, -9.5], max: [4.6, -4.8]}
  - rect: {min: [5.6, -9.5], max: [6.4, -4.8]}
  - rect: {min: [7.4, -9.5], max: [9.0, -4.3]}
  - rect: {min: [10.5, -9.5], max: [13.5, -8.3]}
  - rect: {min: [13.5, -9.5], max: [19.0, -6.8]}
  - rect: {min: [15.5, -6.8], max: [16.5, -6.3]}
  - rect: {min: [18.5, -7.2], max: [27.0, -4.8]}
  - rect: {min: [22.5, -8.3], max: [24.0, -7.2]}
free_hints:
  - [0.5, -7.5]
  - [-8.0, 6.6]
  - [-7.5, -1.5]
  - [-7.5, -4.5]
  - [-7.5, 0.0]
  - [11.0, 8.0]
  - [27.0, 1.0]
  - [27.0, 5.0]
  - [20.0, 8.0]
  - [27.5, -4.0]
  - [3.3, -7.5]
  - [5.1, -7.5]
  - [6.9, -7.5]
