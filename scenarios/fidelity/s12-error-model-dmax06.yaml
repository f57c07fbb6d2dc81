# The identification order (doc/results.md, study step 1 revisited): the error model was chosen
# at D_max = 0.4 m (persistent 4.7 vs exact 5.1 points); D_max then moved to 0.6 m. Table IV(a)
# with the persistent model and the shipped set otherwise (paper-base.yaml: D_max = 0.6 m,
# d0 = 0.5 m); the exact side is paper-tables.yaml's emergency stop (the same 100 crowds).
# 9 pairs × 100 crowds = 900 runs of 20 s.   scripts/fidelity/study.sh error-model-dmax06
name: fidelity-s12-error-model-dmax06
seed: 2016
crowds: 100
duration: 20
scenario: ../paper-base.yaml
grid:
  strategy: [emergency-stop]
  horizon: [1.8]
  fov_radius: [4]
  crowd_speed: [0.5]
  crowd_size: [16]
  position_error: [0, 0.15, 0.3]
  velocity_error: [0, 0.05, 0.1]
  error_model: [persistent]
  d0: [0.5]
