# Identification study, step 5 (doc/results.md, "Identification study"): the crowd's lateral
# speeds ṁʸ N(0, 0.2) without the clip (the text of §V read alone), against the
# shipped N(0, 0.2) clipped to ±0.2 m/s; Table IV(a) with the chosen set of steps 1-4 (exact
# estimates, D_max = 0.6 m, d0 = 0.5 m). 9 pairs × 100 crowds = 900 runs of 20 s.
#   scripts/fidelity/study.sh lateral-speeds
name: fidelity-s5-lateral-normal
seed: 2016
crowds: 100
duration: 20
scenario: ../paper-base.yaml
crowd:
  clip_lateral_speed: false
grid:
  strategy: [emergency-stop]
  horizon: [1.8]
  fov_radius: [4]
  crowd_speed: [0.5]
  crowd_size: [16]
  position_error: [0, 0.15, 0.3]
  velocity_error: [0, 0.05, 0.1]
  error_model: [exact]
  d0: [0.5]
