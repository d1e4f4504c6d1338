# monocle_add_agent(<target> SOURCES <src>... [LIBRARIES <lib>...] [OUTPUT_DIR <dir>]
#                   [SDK_INCLUDE_DIR <dir>])
#
# Builds an agent plugin the way the host expects it: a MODULE library that
# exports exactly one symbol (monocle_agent_entry_v1), with hidden visibility
# everywhere else and -z defs so an undefined symbol fails at link time rather
# than at load time on a user's machine. From an installed monocle it comes
# with find_package(monocle); from a source tree:
#   include(<monocle>/sdk/cmake/MonocleAgent.cmake)
# SDK_INCLUDE_DIR builds against another copy of the SDK headers instead of
# this SDK's (the test suite's frozen revision-1 copy, tests/abi/v1).
# The version script lies beside this file in both trees; the headers are
# ../include in the source tree, and MONOCLE_SDK_INCLUDE_DIR once installed
# (set by monocleConfig.cmake).
set(_MONOCLE_AGENT_MAP "${CMAKE_CURRENT_LIST_DIR}/agent.map" CACHE INTERNAL "")
if(DEFINED MONOCLE_SDK_INCLUDE_DIR)
  set(_MONOCLE_SDK_INCLUDE_DIR "${MONOCLE_SDK_INCLUDE_DIR}" CACHE INTERNAL "")
else()
  set(_MONOCLE_SDK_INCLUDE_DIR "${CMAKE_CURRENT_LIST_DIR}/../include" CACHE INTERNAL "")
endif()

function(monocle_add_agent target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR;SDK_INCLUDE_DIR" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SDK_INCLUDE_DIR)
    set(ARG_SDK_INCLUDE_DIR ${_MONOCLE_SDK_INCLUDE_DIR})
  endif()
  add_library(${target} MODULE ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    C_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(ARG_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIR})
  elseif(DEFINED MONOCLE_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MONOCLE_PLUGIN_OUTPUT_DIR})
  endif()
  target_include_directories(${target} PRIVATE ${ARG_SDK_INCLUDE_DIR})
  target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES})
  target_link_options(${target} PRIVATE
    -Wl,-z,defs
    -Wl,--version-script=${_MONOCLE_AGENT_MAP})
  if(DEFINED MONOCLE_WARNINGS)
    target_compile_options(${target} PRIVATE ${MONOCLE_WARNINGS})
  endif()
endfunction()
