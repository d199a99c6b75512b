hip:
  motion: gait
  locked_angle_deg: 0
