# Overtaking: one person starting 2 m behind the robot and walking at 1.0 m/s along +x passes it
# (crowds/overtaking.csv).
#
#   crowdwalk compare scenarios/library/overtaking.yaml
#   crowdwalk run scenarios/library/overtaking.yaml --out runs/overtaking
#
# The people move by crowd.model: constant-velocity (the paper's, default), orca or social-force
# (doc/crowd.md §9-11); sees_robot: false makes reactive people ignore the robot as in the paper.
controller:
  horizon: 1.8
  reference_velocity: [0.5, 0]
simulation:
  duration: 20
crowd:
  file: crowds/overtaking.csv
  model: social-force
  sees_robot: true
perception:
  fov_radius: 4
strategy:
  name: relaxed-collisions
  min_separation: 0.5
