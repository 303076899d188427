# A gap that closes and reopens: two people step across the corridor and back,
# standing 4 s at each wall, half a cycle apart.
name: corridor/gap_closes_reopens
world: ../../../worlds/interactions/corridor.yaml
seed: 2905
timeout: 90
robot: {start: [1.5, 1.55], start_yaw: 0.0, goal: [22.5, 1.55]}
agents:
  - waypoints: [{at: [9.0, 0.7], wait: 4}, {at: [9.0, 2.4], wait: 4}]
  - waypoints: [{at: [14.0, 2.4], wait: 4}, {at: [14.0, 0.7], wait: 4}]
