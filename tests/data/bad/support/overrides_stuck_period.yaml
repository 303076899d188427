# overrides with a stuck-rule sample period of 0 on line 4
sim:
  pedestrians:
    stuck_period: 0
