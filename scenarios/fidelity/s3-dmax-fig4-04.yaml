# Identification study, step 3: D_max on the Fig. 4 claims (screening, 25 crowds): the Fig. 4
# grid (paper-fig4.yaml) with D_max = 0.4 m (the formulation's default, no base scenario).
# 3 H × 3 ṁˣ × 8 R × 25 crowds = 1800 runs of 20 s.   scripts/fidelity/study.sh dmax
name: fidelity-s3-dmax-fig4-04
seed: 2016
crowds: 25
duration: 20
grid:
  strategy: [emergency-stop]
  horizon: [1.0, 1.8, 2.6]
  fov_radius: {from: 1, to: 8, step: 1}
  crowd_speed: [0.5, 1.0, 1.5]
  uncertainty: [[0, 0]]
  error_model: [exact]
