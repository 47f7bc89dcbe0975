target_sources(satlayout PRIVATE
  part.cpp
  mass_properties.cpp
)
