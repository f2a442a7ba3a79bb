# `cmake --install` gives a copy that works on its own: installed to a
# temporary prefix, moved, run with a clean environment and the source and
# build trees hidden, it finds everything inside the prefix, draws a tiny
# sweep's figures and launches agents over DDS.
add_test(NAME install_works_alone
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
    ${PROJECT_SOURCE_DIR})
set_tests_properties(install_works_alone PROPERTIES
  LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 600)
