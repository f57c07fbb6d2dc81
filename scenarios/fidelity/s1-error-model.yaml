# Identification study, step 1 (doc/results.md, "Identification study"): the perception error
# model on Table IV(a), the emergency stop under the nine uncertainty pairs, 100 crowds each.
# 4 models × 9 pairs × 100 crowds = 3600 runs of 20 s.   scripts/fidelity/study.sh error-model
name: fidelity-s1-error-model
seed: 2016
crowds: 100
duration: 20
grid:
  strategy: [emergency-stop]
  position_error: [0, 0.15, 0.3]
  velocity_error: [0, 0.05, 0.1]
  error_model: [redrawn, persistent, exact, tracked]
