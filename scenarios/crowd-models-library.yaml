# The crowd models against the paper's strategies on the scenario library's archetypes (issue 17):
# the four strategies × the three models that run on stored crowd sets (constant-velocity, orca,
# social-force) × people that see the robot or not × the six seeded archetypes of the generator
# (doc/crowd.md §2.1: the paper's crossing crowd, a frontal approach, a perpendicular crossing, an
# overtaking stream, a bidirectional corridor, groups), 16 people at 0.5 m/s, 100 crowds each
# (seeds derive_seed(2016, k), the same k-th seed for every archetype), R = 4 m, 14400 runs of 20 s.
#
#   crowdwalk sweep scenarios/crowd-models-library.yaml --out runs/crowd-models-library --jobs 2
#   crowdwalk report runs/crowd-models-library
#
# The crossing runs are crowd-models.yaml's runs (the same ids: crossing is the archetype's
# default, not hashed). The replay windows run on recordings (scenarios/library/zara0*-window.yaml).
name: crowd-models-library
description: 4 strategies x 3 crowd models x sees_robot x 6 archetypes x 100 crowds (M = 16)
seed: 2016
crowds: 100
duration: 20
grid:
  strategy: [emergency-stop, deferrable-stop, relaxed-collisions, relaxed-all]
  horizon: [1.8]
  fov_radius: [4]
  crowd_speed: [0.5]
  crowd_size: [16]
  uncertainty: [[0, 0]]
  d0: [0.5]
  crowd_model: [constant-velocity, orca, social-force]
  sees_robot: [true, false]
  crowd_archetype: [crossing, frontal-approach, perpendicular-crossing, overtaking, bidirectional-corridor, group]
