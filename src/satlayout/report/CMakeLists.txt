# Writers: they draw and serialise results, never recompute them.
satlayout_add_layer(report
  SOURCES mass_json.cpp thruster_svg.cpp layout_svg.cpp thruster_report.cpp layout_result_json.cpp layout_run_files.cpp layout_result_check.cpp
  DEPS satlayout_optimize)
