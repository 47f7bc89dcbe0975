# Harness (docs/harness.md): the mounting faces and their portals, the
# routed length between connector points (exact, subgradient and smooth),
# connection lists and harness mass, and the reader of the connection list.
satlayout_add_layer(harness
  SOURCES harness_geometry.cpp harness_routing.cpp harness.cpp harness_reader.cpp
  DEPS satlayout_io)
