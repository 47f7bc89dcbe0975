# The one place that talks to the optimisation libraries (NLopt, LBFGSpp, pagmo): the
# algorithms, and the drivers that apply them to the models' problems.
# One source a line, so that parallel additions merge without conflict.
satlayout_add_layer(optimize
  SOURCES
    lbfgs.cpp
    annealing.cpp
    ranked_descent.cpp
    stall_window.cpp
    layout_algorithm_settings.cpp
    internal/layout_run_stages.cpp
    layout_optimizer.cpp
    layout_runs.cpp
    thruster_optimizer.cpp
    thruster_study.cpp
    bus_assignment_milp.cpp
    bus_assignment_pso.cpp
    bus_design.cpp
  DEPS satlayout_layout satlayout_thrusters satlayout_thruster_design satlayout_bus
  PRIVATE_DEPS ${SATLAYOUT_NLOPT_TARGET} ${SATLAYOUT_LBFGSPP_TARGET} Pagmo::pagmo PkgConfig::CBC TBB::tbb)
