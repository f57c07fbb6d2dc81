# Dense random field: 50 people (0.6 per m2) at 0.5 m/s in the 10 m x 8 m area, crowd seed 7.
#
#   crowdwalk compare scenarios/library/dense-random-field.yaml
#   crowdwalk run scenarios/library/dense-random-field.yaml --out runs/dense-random-field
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
    size: 50
    crowd_speed: 0.5
  seed: 7
  model: orca
  sees_robot: true
perception:
  fov_radius: 4
strategy:
  name: relaxed-collisions
  min_separation: 0.5
