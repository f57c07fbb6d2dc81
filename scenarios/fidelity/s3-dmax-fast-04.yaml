# Identification study, step 3: the Fig. 4 claim "crowds at 1–1.5 m/s fail more than 50 %" at
# full size with D_max = 0.4 m (the formulation's default): R ∈ {6, 8} m ≥ R_min for every H
# but (2.6 s, 1.5 m/s) at R = 6 m (its R_min = 5.2 m), where the failure rate no longer varies
# with R. 3 H × 2 ṁˣ × 2 R × 100 crowds = 1200 runs of 20 s.   scripts/fidelity/study.sh dmax
name: fidelity-s3-dmax-fast-04
seed: 2016
crowds: 100
duration: 20
grid:
  strategy: [emergency-stop]
  horizon: [1.0, 1.8, 2.6]
  fov_radius: [6, 8]
  crowd_speed: [1.0, 1.5]
  uncertainty: [[0, 0]]
  error_model: [exact]
