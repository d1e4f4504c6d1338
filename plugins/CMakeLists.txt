# The agents shipped with monocle. common/ is not an agent: it is the static
# helper library they link (monocle_plugin_common), so it comes first, by name.
add_subdirectory(common)

# monocle_add_builtin_agent(<id> SOURCES <src>... [OPENCV <component>...])
#
# One shipped agent from the folder that calls it: the implementation library
# monocle_agent_<id>_impl (SOURCES, everything but plugin.cpp; the agent tests
# in tests/agents/<id>/ link it too) and the plugin monocle_agent_<id> built
# from plugin.cpp with monocle_add_agent(). The library sees sdk/,
# plugins/common and the listed OpenCV components (core, imgproc, ...) only.
function(monocle_add_builtin_agent id)
  cmake_parse_arguments(ARG "" "" "SOURCES;OPENCV" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS OR NOT ARG_SOURCES)
    message(FATAL_ERROR "monocle_add_builtin_agent(${id} SOURCES <src>... [OPENCV <component>...])")
  endif()
  set(_impl monocle_agent_${id}_impl)
  add_library(${_impl} STATIC ${ARG_SOURCES})
  target_include_directories(${_impl} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${_impl} PRIVATE ${MONOCLE_WARNINGS})
  list(TRANSFORM ARG_OPENCV PREPEND opencv_ OUTPUT_VARIABLE _opencv)
  target_link_libraries(${_impl} PUBLIC monocle::sdk monocle_plugin_common ${_opencv})
  monocle_add_agent(monocle_agent_${id} SOURCES plugin.cpp LIBRARIES ${_impl})
  install(TARGETS monocle_agent_${id} LIBRARY DESTINATION ${MONOCLE_INSTALL_PLUGINDIR}
    COMPONENT runtime)
  set_property(GLOBAL APPEND PROPERTY MONOCLE_BUILTIN_AGENTS monocle_agent_${id})
endfunction()

# Every other sub-folder with a CMakeLists.txt is one agent plugin.
file(GLOB _agent_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir IN LISTS _agent_dirs)
  get_filename_component(_name ${_dir} NAME)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt AND NOT _name STREQUAL "common")
    add_subdirectory(${_dir})
  endif()
endforeach()
