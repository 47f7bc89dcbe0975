# The installed package (docs/install.md): a consumer project built and run
# against `cmake --install` of this build tree.
add_test(NAME InstallPackage.ConsumerBuildsAndRunsAgainstTheInstallTree
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build_consumer.cmake)
set_tests_properties(InstallPackage.ConsumerBuildsAndRunsAgainstTheInstallTree PROPERTIES TIMEOUT 600)
