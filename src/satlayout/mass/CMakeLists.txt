satlayout_add_layer(mass
  SOURCES part.cpp mass_properties.cpp parts_reader.cpp
  DEPS satlayout_io)
