# Writes OUT (version.h): the project's VERSION and the commit of the sources
# at SOURCE_DIR ("unknown" outside a git checkout; "+changes" when the tree
# differs from it). Run at every build; the file is rewritten only when it changes.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse --short=12 HEAD OUTPUT_VARIABLE commit
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR commit STREQUAL "")
  set(commit "unknown")
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" diff --quiet HEAD -- RESULT_VARIABLE dirty ERROR_QUIET)
  if(NOT dirty EQUAL 0)
    set(commit "${commit}+changes")
  endif()
endif()
set(text "#pragma once\n// written by apps/version.cmake at build time\n#define ELEVSIM_VERSION \"${VERSION}\"\n#define ELEVSIM_COMMIT \"${commit}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
