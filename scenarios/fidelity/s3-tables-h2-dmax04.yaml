# Identification study, step 3 (held out, not used for the choice): Table V(a), Hierarchy 2,
# with the exact error model and D_max = 0.4 m (the formulation's default), to show what the
# held-out table gives for each reading of D_max. 9 pairs × 100 crowds = 900 runs of 20 s.
name: fidelity-s3-tables-h2-dmax04
seed: 2016
crowds: 100
duration: 20
grid:
  strategy: [relaxed-collisions]
  position_error: [0, 0.15, 0.3]
  velocity_error: [0, 0.05, 0.1]
  error_model: [exact]
