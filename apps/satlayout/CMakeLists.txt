# CLI11 headers are slow to compile: only main.cpp includes them.
add_executable(satlayout_cli
  main.cpp
  design_command.cpp
  massprops_command.cpp
  schema_command.cpp
  layout_command.cpp
  layout_design_command.cpp
  thrusters_command.cpp
  thrusters_design_command.cpp
  thrusters_simulate_command.cpp
)
set_target_properties(satlayout_cli PROPERTIES OUTPUT_NAME satlayout)
target_link_libraries(satlayout_cli PRIVATE satlayout satlayout_flags CLI11::CLI11)
install(TARGETS satlayout_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
