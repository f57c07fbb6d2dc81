# Identification study, step 7 (doc/results.md): a diagnosis, not a choice. Every Hierarchy 2 fall
# of the shipped Tables sweep starts with an alarm at t = 0 and an evasion to the robot's right
# while the right foot is the first support; here the left foot is (the shipped area and set).
# 2 strategies × 9 pairs × 100 crowds = 1800 runs of 20 s.   scripts/fidelity/study.sh first-support
name: fidelity-s7-first-support-left
seed: 2016
crowds: 100
duration: 20
scenario: s7-first-support-left-base.yaml
grid:
  strategy: [emergency-stop, relaxed-collisions]
  horizon: [1.8]
  fov_radius: [4]
  crowd_speed: [0.5]
  crowd_size: [16]
  position_error: [0, 0.15, 0.3]
  velocity_error: [0, 0.05, 0.1]
  error_model: [exact]
  d0: [0.5]
