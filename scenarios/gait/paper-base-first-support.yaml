# The base of the Tables IV–V sweep (../paper-base.yaml) with one part of adaptive step timing on
# (doc/walking.md §2): in double support the first foot is chosen by the hierarchy's own order;
# every period keeps its nominal 0.8 s. Used by paper-tables-first-support.yaml.
robot:
  max_feet_separation: 0.6     # D_max [m] = 2L, as in ../paper-base.yaml
strategy:
  adaptive_timing:
    first_support: true
