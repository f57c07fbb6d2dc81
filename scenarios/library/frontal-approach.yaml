# Frontal approach: one person 8 m ahead walking straight at the robot at 0.8 m/s
# (crowds/frontal-approach.csv).
#
#   crowdwalk compare scenarios/library/frontal-approach.yaml
#   crowdwalk run scenarios/library/frontal-approach.yaml --out runs/frontal-approach
#
# The people move by crowd.model: constant-velocity (the paper's, default), orca or social-force
# (doc/crowd.md §9-11); sees_robot: false makes reactive people ignore the robot as in the paper.
controller:
  horizon: 1.8
  reference_velocity: [0.5, 0]
simulation:
  duration: 20
crowd:
  file: crowds/frontal-approach.csv
  model: orca
  sees_robot: true
perception:
  fov_radius: 4
strategy:
  name: relaxed-collisions
  min_separation: 0.5
