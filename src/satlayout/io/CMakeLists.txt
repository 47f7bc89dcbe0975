target_sources(satlayout PRIVATE
  spec_node.cpp
  parts_reader.cpp
  mass_json.cpp
  atomic_file.cpp
  text_table.cpp
  svg_document.cpp
  thruster_svg.cpp
)
