# The typed API (docs/architecture.md, "The API"): one unit per capability,
# request -> run_* -> result -> write_*; the CLI, the pipeline and the
# Python module call these. One source a line, so that parallel additions
# merge without conflict.
satlayout_add_layer(api
  SOURCES
    run_hooks.cpp
    massprops.cpp
    thrusters_analyze.cpp
    thrusters_allocate.cpp
    thrusters_optimize.cpp
    thrusters_study.cpp
    thrusters_compare.cpp
    thrusters_simulate.cpp
    layout_optimize.cpp
    layout_check.cpp
    layout_design.cpp
  DEPS satlayout_report)
