# The other two strategies of Tables IV-V on the headline's 1000 crowds (doc/results.md, "Tables
# IV(a) and V(a) on 1000 crowds"): the deferrable stop (Table IV(b)) and Hierarchy 3 (relaxed-all,
# Table V(b)), which claims 3, 4, 6 and 7 need; with s11-sample-size.yaml the four strategies of
# paper-tables.yaml on 1000 crowds (crowds 0-99 are paper-tables' own runs). No setting differs.
# 2 strategies × 9 pairs × 1000 crowds = 18,000 runs of 20 s.   scripts/fidelity/study.sh sample-size-claims
name: fidelity-s13-sample-size-others
seed: 2016
crowds: 1000
duration: 20
scenario: ../paper-base.yaml
grid:
  strategy: [deferrable-stop, relaxed-all]
  horizon: [1.8]
  fov_radius: [4]
  crowd_speed: [0.5]
  crowd_size: [16]
  position_error: [0, 0.15, 0.3]
  velocity_error: [0, 0.05, 0.1]
  error_model: [exact]
  d0: [0.5]
