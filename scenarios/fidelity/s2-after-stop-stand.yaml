# Identification study, step 2: what the emergency stop does after a stop. Table IV(a) with the
# error model of step 1 (exact) and a robot that stands for good once stopped; the resuming robot
# (the default) is step 1's exact group. 9 pairs × 100 crowds = 900 runs of 20 s.
#   scripts/fidelity/study.sh after-stop
name: fidelity-s2-after-stop-stand
seed: 2016
crowds: 100
duration: 20
scenario: s2-after-stop-stand-base.yaml
grid:
  strategy: [emergency-stop]
  position_error: [0, 0.15, 0.3]
  velocity_error: [0, 0.05, 0.1]
  error_model: [exact]
