# The crowd models against the paper's strategies (issue 17): the four strategies × the three
# models that run on stored crowd sets (constant-velocity, orca, social-force) × people that see
# the robot or not, on 100 crowds of the paper's crossing crowd (Table III: 16 people at 0.5 m/s,
# R = 4 m), 2400 runs of 20 s. The robot perceives as in the paper (constant-velocity prediction,
# eq. 9) whatever the model: the factor measures what a reactive world does to the strategies.
#
#   crowdwalk sweep scenarios/crowd-models.yaml --out runs/crowd-models --jobs 2
#   crowdwalk report runs/crowd-models
#
# constant-velocity people never react, so its two sees_robot rows are the same runs (a check).
# The replay windows of the library (scenarios/library/zara0*-window.yaml) run on recordings, not
# on crowd sets: compare them with `crowdwalk compare`.
name: crowd-models
description: 4 strategies x 3 crowd models x sees_robot x 100 crowds, Table III crowd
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
