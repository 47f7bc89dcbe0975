# Writers: they draw and serialise results, never recompute them.
satlayout_add_layer(report
  SOURCES mass_json.cpp thruster_svg.cpp layout_svg.cpp thruster_report.cpp layout_result_json.cpp
          bus_result_json.cpp bus_svg.cpp bus_summary_md.cpp
  DEPS satlayout_optimize)
