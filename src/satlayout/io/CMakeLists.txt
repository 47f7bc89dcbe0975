# Domain-free input and output: validated YAML, SVG, atomic files, text tables.
satlayout_add_layer(io
  SOURCES spec_node.cpp spec_fields.cpp spec_schema.cpp atomic_file.cpp text_table.cpp svg_document.cpp html_document.cpp spec_locate.cpp yaml_subset.cpp output_folder.cpp output_set.cpp json_output.cpp
  DEPS satlayout_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp)
