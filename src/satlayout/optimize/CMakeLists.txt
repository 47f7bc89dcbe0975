# The one place that talks to the optimisation libraries (NLopt, pagmo): the
# algorithms, and the drivers that apply them to the models' problems.
satlayout_add_layer(optimize
  SOURCES lbfgs.cpp annealing.cpp layout_optimizer.cpp layout_runs.cpp
  DEPS satlayout_layout satlayout_thrusters
  PRIVATE_DEPS ${SATLAYOUT_NLOPT_TARGET} TBB::tbb)
