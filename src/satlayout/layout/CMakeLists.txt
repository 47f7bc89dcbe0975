satlayout_add_layer(layout
  SOURCES exact_geometry.cpp layout_spec.cpp layout_spec_reader.cpp circle_cover.cpp
          layout_problem.cpp layout_verifier.cpp
  DEPS satlayout_mass)
