# Base scenario of step 7's diagnosis (doc/results.md, "Identification study"): paper-base.yaml with
# the robot's first single support on the left foot (simulation.first_support), so that its
# right foot swings first.
robot:
  max_feet_separation: 0.6     # D_max [m] = 2L (paper-base.yaml)
simulation:
  first_support: left
