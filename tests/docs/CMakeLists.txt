# The docs stand alone: no path outside the repository, no broken relative
# link, no word on who or when they were written.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_stand_alone
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs_stand_alone.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_stand_alone PROPERTIES LABELS unit)

# Every environment variable the programs read is in README.md's table.
add_test(NAME env_vars_documented
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/env_vars_documented.py ${PROJECT_SOURCE_DIR})
set_tests_properties(env_vars_documented PROPERTIES LABELS unit)
