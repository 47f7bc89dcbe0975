# The thruster configuration design problem (issue 8): design input, encoding,
# objectives and constraints. No optimiser here: optimize/ applies those.
satlayout_add_layer(thruster_design
  SOURCES design_spec.cpp design_reader.cpp design_encoding.cpp plume_geometry.cpp design_evaluation.cpp
          design_problem.cpp
  DEPS satlayout_thrusters)
