# Writers: they draw and serialise results, never recompute them.
# One source a line, so that parallel additions merge without conflict.
satlayout_add_layer(report
  SOURCES
    mass_json.cpp
    thruster_svg.cpp
    layout_svg.cpp
    thruster_report.cpp
    layout_result_json.cpp
    layout_run_files.cpp
    layout_result_check.cpp
    chart_svg.cpp
    chart_axes.cpp
    thruster_yaml.cpp
    thruster_design_report.cpp
    thruster_design_svg.cpp
    attitude_report.cpp
    attitude_svg.cpp
    bus_result_json.cpp
    bus_svg.cpp
    bus_summary_md.cpp
  DEPS satlayout_optimize satlayout_attitude)
