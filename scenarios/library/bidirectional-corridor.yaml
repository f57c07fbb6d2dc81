# Bidirectional corridor: the crowd split in two opposite streams of 10 people, -x at 0.6 m/s on
# the robot's left, +x at 0.3 m/s on its right (crowds/bidirectional-corridor.csv; positions drawn
# once with Python random.Random(17) and stored).
#
#   crowdwalk compare scenarios/library/bidirectional-corridor.yaml
#   crowdwalk run scenarios/library/bidirectional-corridor.yaml --out runs/bidirectional-corridor
#
# The people move by crowd.model: constant-velocity (the paper's, default), orca or social-force
# (doc/crowd.md §9-11); sees_robot: false makes reactive people ignore the robot as in the paper.
controller:
  horizon: 1.8
  reference_velocity: [0.5, 0]
simulation:
  duration: 20
crowd:
  file: crowds/bidirectional-corridor.csv
  model: social-force
  sees_robot: true
perception:
  fov_radius: 4
strategy:
  name: relaxed-collisions
  min_separation: 0.5
