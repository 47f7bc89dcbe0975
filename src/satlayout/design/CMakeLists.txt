# The design pipeline (issue 12): one mission file through every stage, one report.
# One source a line, so that parallel additions merge without conflict.
satlayout_add_layer(design
  SOURCES
    mission.cpp
    stage_data.cpp
    stage_cache.cpp
    stage_inputs.cpp
    com_path.cpp
    requirements.cpp
    pipeline.cpp
    design_report.cpp
    input_kinds.cpp
  DEPS
    satlayout_api
    satlayout_thermal
    satlayout_harness
  PRIVATE_DEPS yaml-cpp)
