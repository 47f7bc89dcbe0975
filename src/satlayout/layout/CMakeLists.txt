target_sources(satlayout PRIVATE
  exact_geometry.cpp
  layout_spec.cpp
  layout_spec_reader.cpp
  circle_cover.cpp
  layout_problem.cpp
  layout_verifier.cpp
  layout_optimizer.cpp
  layout_result_json.cpp
)
