# Base scenario of s2-after-stop-stand.yaml: once an emergency stop has brought the robot to
# rest it stands for good (strategy.replan_when_stopped: false) instead of re-planning each cycle
# and resuming when a safe plan exists [default: true].
strategy:
  replan_when_stopped: false
