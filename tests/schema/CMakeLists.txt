# The JSON Schemas of schemas/ against the examples and the bad-input corpus
# (python3-jsonschema, python3-yaml: scripts/setup.sh). Debian's python3 first,
# whose packages setup.sh installs.
find_program(SATLAYOUT_PYTHON3 NAMES python3 HINTS /usr/bin REQUIRED)
add_test(NAME schema_examples_and_bad_inputs
         COMMAND ${SATLAYOUT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_schemas.py ${PROJECT_SOURCE_DIR})
