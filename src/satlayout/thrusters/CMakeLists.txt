target_sources(satlayout PRIVATE
  thruster_config.cpp
  capability.cpp
)
