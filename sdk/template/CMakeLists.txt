# {{name}}: a monocle agent plugin (made by `monocle new-agent {{name}}`).
#   cmake -S . -B build [-DCMAKE_PREFIX_PATH=<monocle prefix>]
#   cmake --build build && ctest --test-dir build
# builds build/plugins/monocle_agent_{{name}}.so and its tests (README.md).
cmake_minimum_required(VERSION 3.25)
project({{name}} VERSION 0.1.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# monocle::sdk (the C ABI and the C++ helper, header-only) and
# monocle_add_agent(); the package makes the build Release unless told otherwise.
find_package(monocle 0.1 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)

set(AGENT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# The agent's code as a library of its own, so that the unit tests call the
# same code the plugin exports, without a second entry point. Hidden
# visibility like the plugin, so nothing of it leaks out of the .so.
add_library({{name}}_core STATIC src/agent.cpp)
target_include_directories({{name}}_core PUBLIC src)
target_link_libraries({{name}}_core PUBLIC monocle::sdk opencv_core opencv_imgproc)
target_compile_options({{name}}_core PRIVATE ${AGENT_WARNINGS})
set_target_properties({{name}}_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# The plugin: a MODULE library that exports only monocle_agent_entry_v1, in a
# folder of its own so that MONOCLE_PLUGIN_PATH=build/plugins finds it alone.
monocle_add_agent(monocle_agent_{{name}}
  SOURCES src/plugin.cpp
  LIBRARIES {{name}}_core
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)

option(BUILD_TESTING "Build the unit tests (GoogleTest)" ON)
if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)

  # The agent's class on generated frames, called directly through the SDK.
  add_executable(test_{{name}} tests/test_agent.cpp)
  target_link_libraries(test_{{name}} PRIVATE {{name}}_core GTest::gtest_main)
  target_compile_options(test_{{name}} PRIVATE ${AGENT_WARNINGS})
  gtest_discover_tests(test_{{name}})

  # The built .so through the C ABI, as the host loads it.
  add_executable(test_{{name}}_plugin tests/test_plugin.cpp)
  target_link_libraries(test_{{name}}_plugin PRIVATE monocle::sdk opencv_core opencv_imgproc
    GTest::gtest_main ${CMAKE_DL_LIBS})
  target_compile_options(test_{{name}}_plugin PRIVATE ${AGENT_WARNINGS})
  target_compile_definitions(test_{{name}}_plugin PRIVATE
    PLUGIN_FILE="$<TARGET_FILE:monocle_agent_{{name}}>")
  add_dependencies(test_{{name}}_plugin monocle_agent_{{name}})
  gtest_discover_tests(test_{{name}}_plugin)
endif()
