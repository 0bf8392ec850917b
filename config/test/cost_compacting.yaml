# The compacting snow's study with the levers of issue #31 that hold without bias: one load
# staircase per plate bed and radius (the default protocol), full domains (the mirror planes'
# half and quarter beds sink 9-11 % more: docs/domain.md). Its cost from a sample of its jobs,
# beside config/test/cost_deadload_full.yaml on the same machine:
#   python benchmarks/study_sample.py --configfile config/test/cost_compacting.yaml
extends: ../snow/compacting_stiff.yaml
run: cost_compacting
# (the staircase and the full domains are the defaults)
