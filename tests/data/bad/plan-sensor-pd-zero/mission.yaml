sensor:
  p_d: 0
  p_fa: 0
