# The base of the Tables IV–V sweep (../paper-base.yaml) with adaptive step timing on
# (doc/walking.md §2): in double support the first foot is chosen, and the current support
# period lasts 0.5–1.0 s, the best of the candidates by the hierarchy's own order.
# Used by paper-tables-adaptive.yaml; the pairing with ../paper-tables.yaml is in doc/results.md.
robot:
  max_feet_separation: 0.6     # D_max [m] = 2L, as in ../paper-base.yaml
strategy:
  adaptive_timing:
    first_support: true
    min_step_duration: 0.5
    max_step_duration: 1.0
