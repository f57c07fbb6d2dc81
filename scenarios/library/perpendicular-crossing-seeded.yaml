# perpendicular-crossing, seeded: a stream of 16 crossing from the right toward +y (x in [2, 9), y in [-9, -2)) at 0.375-0.625 m/s,
# drawn from crowd seed 7 by the archetype's generator (doc/crowd.md §2.1: the ranges, the minimal
# distances 0.6 m between people and d0 from the robot, the order of the draws). Another seed gives
# another crowd of the same archetype; the sweep scenarios/crowd-models-library.yaml runs 100 of them.
#
#   crowdwalk compare scenarios/library/perpendicular-crossing-seeded.yaml
#   crowdwalk run scenarios/library/perpendicular-crossing-seeded.yaml --out runs/perpendicular-crossing-seeded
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
    archetype: perpendicular-crossing
    size: 16
    crowd_speed: 0.5
  seed: 7
  model: orca
  sees_robot: true
perception:
  fov_radius: 4
strategy:
  name: relaxed-collisions
  min_separation: 0.5
