render:
  rod:
    file: ""
    offset_mm: [0, 0, 0]
    rotation_deg: [0, 0, 0]
    scale: 1
    color: ""
  pylon:
    file: ""
    offset_mm: [0, 0, 0]
    rotation_deg: [0, 0, 0]
    scale: 1
    color: ""
