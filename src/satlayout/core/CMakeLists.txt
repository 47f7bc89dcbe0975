satlayout_add_layer(core
  SOURCES error.cpp units.cpp progress.cpp content_hash.cpp validation.cpp interrupt.cpp input_file.cpp vector_math.cpp physical_limits.cpp name_rule.cpp rotation.cpp quaternion.cpp
  DEPS Eigen3::Eigen fmt::fmt)
target_compile_definitions(satlayout_core PUBLIC SATLAYOUT_VERSION="${PROJECT_VERSION}")
