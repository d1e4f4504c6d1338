# Run at every build (core/CMakeLists.txt, target monocle_build_commit): writes
# OUT, a C++ file defining monocle::kBuildCommit, the checkout's short commit
# ("-modified" when the work tree has changes, "unknown" outside git). The file
# is rewritten only when the text changes, so an unchanged commit relinks
# nothing. Inputs: SOURCE_DIR, OUT.
execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse --short HEAD
  OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _status)
if(NOT _status EQUAL 0 OR NOT _commit)
  set(_commit "unknown")
else()
  execute_process(COMMAND git -C ${SOURCE_DIR} diff --quiet HEAD --
    RESULT_VARIABLE _dirty OUTPUT_QUIET ERROR_QUIET)
  if(_dirty EQUAL 1)
    string(APPEND _commit "-modified")
  endif()
endif()
string(CONFIGURE [=[
// Written by cmake/BuildCommit.cmake at build time; do not edit.
#include "build_commit.hpp"

namespace monocle {
const char* const kBuildCommit = "@_commit@";
}  // namespace monocle
]=] _text @ONLY)
set(_old "")
if(EXISTS ${OUT})
  file(READ ${OUT} _old)
endif()
if(NOT _old STREQUAL _text)
  file(WRITE ${OUT} "${_text}")
endif()
