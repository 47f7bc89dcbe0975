satlayout_add_layer(layout
  SOURCES exact_geometry.cpp layout_spec.cpp layout_spec_reader.cpp optimizer_settings.cpp circle_cover.cpp
          layout_problem.cpp layout_verifier.cpp layout_quantities.cpp
          overlap_term.cpp domain_term.cpp pair_distance_term.cpp near_wall_term.cpp
          com_box_term.cpp objective_term.cpp inertia_angle_term.cpp stability_term.cpp
  DEPS satlayout_mass)
