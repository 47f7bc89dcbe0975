target_sources(satlayout PRIVATE
  error.cpp
  units.cpp
  progress.cpp
)
