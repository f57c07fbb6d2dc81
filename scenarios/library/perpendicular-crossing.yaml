# Perpendicular crossing: one person crossing the robot's path from its right at 0.8 m/s, on a
# collision course at t = 5 s (crowds/perpendicular-crossing.csv).
#
#   crowdwalk compare scenarios/library/perpendicular-crossing.yaml
#   crowdwalk run scenarios/library/perpendicular-crossing.yaml --out runs/perpendicular-crossing
#
# The people move by crowd.model: constant-velocity (the paper's, default), orca or social-force
# (doc/crowd.md §9-11); sees_robot: false makes reactive people ignore the robot as in the paper.
controller:
  horizon: 1.8
  reference_velocity: [0.5, 0]
simulation:
  duration: 20
crowd:
  file: crowds/perpendicular-crossing.csv
  model: orca
  sees_robot: true
perception:
  fov_radius: 4
strategy:
  name: relaxed-collisions
  min_separation: 0.5
