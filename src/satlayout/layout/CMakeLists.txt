target_sources(satlayout PRIVATE
  exact_geometry.cpp
)
