# Domain-free input and output: validated YAML, SVG, atomic files, text tables.
satlayout_add_layer(io
  SOURCES spec_node.cpp spec_locate.cpp atomic_file.cpp text_table.cpp svg_document.cpp
  DEPS satlayout_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp)
