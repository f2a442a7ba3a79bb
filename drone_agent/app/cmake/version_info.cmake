# Writes OUT (a C++ source) with the project's VERSION and the git revision
# of SOURCE_DIR, touching it only when they changed. Run at every build.
execute_process(
  COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE status ERROR_QUIET)
if(NOT status EQUAL 0 OR revision STREQUAL "")
  set(revision "unknown")
endif()
set(text "// Generated at build time by app/cmake/version_info.cmake.\n#include \"hexswarm/app/version.h\"\n\nnamespace hexswarm {\n\nconst char* ProjectVersion() { return \"${VERSION}\"; }\nconst char* GitRevision() { return \"${revision}\"; }\n\n}  // namespace hexswarm\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
else()
  set(old "")
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
