# A group of four walking together toward the robot at 0.5 m/s, a 2 x 2 block 0.6 m apart
# (crowds/group.csv).
#
#   crowdwalk compare scenarios/library/group.yaml
#   crowdwalk run scenarios/library/group.yaml --out runs/group
#
# The people move by crowd.model: constant-velocity (the paper's, default), orca or social-force
# (doc/crowd.md §9-11); sees_robot: false makes reactive people ignore the robot as in the paper.
controller:
  horizon: 1.8
  reference_velocity: [0.5, 0]
simulation:
  duration: 20
crowd:
  file: crowds/group.csv
  model: orca
  sees_robot: true
perception:
  fov_radius: 4
strategy:
  name: relaxed-collisions
  min_separation: 0.5
