terrain:
  type: level
  incline_deg: 0
  stair_rise_mm: 170
  stair_run_mm: 280
  stair_direction: up
  stair_count: 4
  feature_x_mm: 1000
  obstacle_height_mm: 50
  obstacle_length_mm: 100
