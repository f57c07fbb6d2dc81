# The paper's crossing crowd (Table III): 16 people at 0.5 m/s toward -x in the 10 m x 8 m area
# in front of the robot, lateral speeds N(0, 0.2) clipped; crowd seed 2016 (any seed: crowd.seed).
#
#   crowdwalk compare scenarios/library/crossing-crowd.yaml
#   crowdwalk run scenarios/library/crossing-crowd.yaml --out runs/crossing-crowd
#
# The people move by crowd.model: constant-velocity (the paper's, default), orca or social-force
# (doc/crowd.md §9-11); sees_robot: false makes reactive people ignore the robot as in the paper.
controller:
  horizon: 1.8
  reference_velocity: [0.5, 0]
simulation:
  duration: 20
crowd:
  generate:
    size: 16
    crowd_speed: 0.5
  seed: 2016
  model: constant-velocity
  sees_robot: true
perception:
  fov_radius: 4
strategy:
  name: relaxed-collisions
  min_separation: 0.5
