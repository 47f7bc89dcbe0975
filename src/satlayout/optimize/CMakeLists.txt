target_sources(satlayout PRIVATE
  lbfgs.cpp
  annealing.cpp
)
# NLopt (and pagmo, if an algorithm here ever uses it) stay private to the library.
target_link_libraries(satlayout PRIVATE ${SATLAYOUT_NLOPT_TARGET})
