sensor:
  p_d: 1
  p_fa: 1
