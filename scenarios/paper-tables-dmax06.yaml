# D_max alone (doc/results.md, identification study): the Tables IV–V sweep restricted to
# Hierarchies 2 and 3 with D_max = robot.max_feet_separation = 0.6 m (base scenario below) but the
# earlier error model, errors redrawn every cycle; paper-tables.yaml has both choices.
# 2 strategies × 9 pairs × 100 crowds = 1800 runs of 20 s, on the same crowds and run seeds as
# paper-tables (same seed, crowds, M, ṁˣ, d0), so the runs pair with it crowd by crowd.
#
#   crowdwalk sweep scenarios/paper-tables-dmax06.yaml --out runs/tables-dmax06
#   crowdwalk report runs/tables-dmax06
name: paper-tables-dmax06
description: Tables V(a), V(b) with D_max = 0.6 m and errors redrawn every cycle
seed: 2016
crowds: 100
duration: 20
scenario: paper-tables-dmax06-base.yaml
grid:
  strategy: [relaxed-collisions, relaxed-all]
  horizon: [1.8]
  fov_radius: [4]
  crowd_speed: [0.5]
  crowd_size: [16]
  position_error: [0, 0.15, 0.3]   # ‖m̃‖ [m]
  velocity_error: [0, 0.05, 0.1]   # ‖ṁ̃‖ [m/s]; the pairs are the product, position outermost
  error_model: [redrawn]           # the earlier default
  d0: [0.5]
