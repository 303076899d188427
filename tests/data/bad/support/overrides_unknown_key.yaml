# overrides with a misspelt key on line 4
dgap:
  robot:
    inf_ration: 2
