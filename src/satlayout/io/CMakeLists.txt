# Domain-free input and output: validated YAML, SVG, atomic files, text tables.
satlayout_add_layer(io
  SOURCES spec_node.cpp yaml_subset.cpp atomic_file.cpp output_set.cpp json_output.cpp text_table.cpp svg_document.cpp
  DEPS satlayout_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp)
