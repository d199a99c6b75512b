# Whole-cycle walking onto 4 stairs (17 cm by 28 cm, from x = 1 m), up and down,
# by controller. No stair kinematics are in the data: the library gait walks the
# nearest measured incline, so this asks what a level-walking pattern does at a
# staircase (README: what walking shows). 10 runs, about a minute on 2 cores.
#   mrknee sweep examples/sweeps/terrain_stairs.yaml --jobs 2 --out runs/terrain_stairs
set:
  mode: walk
  gait.source: library
  gait.speed_mps: 1.16
  terrain.type: stairs
list:
  - {terrain.stair_direction: up, controller.type: constant}
  - {terrain.stair_direction: up, controller.type: fsm}
  - {terrain.stair_direction: up, controller.type: sosmc}
  - {terrain.stair_direction: up, controller.type: smc}
  - {terrain.stair_direction: up, controller.type: pd-ct}
  - {terrain.stair_direction: down, controller.type: constant}
  - {terrain.stair_direction: down, controller.type: fsm}
  - {terrain.stair_direction: down, controller.type: sosmc}
  - {terrain.stair_direction: down, controller.type: smc}
  - {terrain.stair_direction: down, controller.type: pd-ct}
