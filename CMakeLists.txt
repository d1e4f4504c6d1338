cmake_minimum_required(VERSION 3.25)
project(monocle VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Environment-sensitive monocular obstacle agents")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Layout of the build tree mirrors an install: bin/monocle finds its plugins in
# ../lib/monocle/plugins relative to itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(MONOCLE_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/monocle/plugins)

# Where an install puts things (docs/install.md). The plugins' folder is fixed
# relative to bin/ because the host finds it from its own place, so a
# relocated prefix works; so is the share folder with the default ontology.
include(GNUInstallDirs)
set(MONOCLE_INSTALL_PLUGINDIR lib/monocle/plugins)
set(MONOCLE_INSTALL_SHAREDIR ${CMAKE_INSTALL_DATADIR}/monocle)
set(MONOCLE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/monocle)
# libmonocle finds bin/ from its libdir (base/install_layout.hpp), in the
# build tree as in an install.
file(RELATIVE_PATH MONOCLE_LIBDIR_TO_BINDIR
  /prefix/${CMAKE_INSTALL_LIBDIR} /prefix/${CMAKE_INSTALL_BINDIR})
# The build tree mirrors the install there too: share/monocle/config is the
# source's config/ (a link, so an edited ontology is used without a rebuild).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/monocle)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/config ${CMAKE_BINARY_DIR}/share/monocle/config SYMBOLIC)
# And share/monocle/template, the agent project `monocle new-agent` fills in.
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/sdk/template ${CMAKE_BINARY_DIR}/share/monocle/template SYMBOLIC)

option(MONOCLE_BUILD_TESTS "Build the test suite" ON)
option(MONOCLE_BUILD_BENCH "Build the benchmarks" ON)
option(MONOCLE_WERROR "Treat warnings as errors" OFF)
# Each host role compiles as one translation unit (faster fresh builds; turn
# off while editing one role to rebuild only the file you change).
option(MONOCLE_UNITY_BUILD "Compile each host role as one translation unit" ON)

set(MONOCLE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
if(MONOCLE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # In a unity build a .cpp is no longer the main file, so g++ warns about a
  # class of its own (AdaptiveScheduler::State) holding a type from its
  # anonymous namespace; both still live in that one .cpp.
  list(APPEND MONOCLE_WARNINGS -Wno-subobject-linkage)
endif()
if(MONOCLE_WERROR)
  list(APPEND MONOCLE_WARNINGS -Werror)
endif()

# Real clips live beside the project (../shared/data); tests skip when absent.
get_filename_component(MONOCLE_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio video features2d calib3d)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem program_options)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# --publish sends decisions to an MQTT broker (core/publish only; Debian
# libpaho-mqttpp-dev).
find_package(PahoMqttCpp REQUIRED)
# GStreamer pipelines are run by the hardware role itself (its bus tells an
# element's error from an end of stream, which OpenCV's backend does not).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSTREAMER REQUIRED IMPORTED_TARGET gstreamer-1.0 gstreamer-app-1.0 gstreamer-video-1.0)

include(cmake/Sanitizers.cmake)

add_subdirectory(sdk)
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(tools)

# What a first run needs and nothing more (tools/setup.sh): the host, the
# scene generator and the shipped agents, not the tests and benchmarks.
get_property(_monocle_agents GLOBAL PROPERTY MONOCLE_BUILTIN_AGENTS)
add_custom_target(host DEPENDS monocle monocle-agent-runner monocle_host scenegen ${_monocle_agents})

if(MONOCLE_FUZZ)
  # The fuzz build is the harnesses and what they link, nothing else.
  enable_testing()
  add_subdirectory(tests/fuzz)
elseif(MONOCLE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MONOCLE_BUILD_BENCH AND NOT MONOCLE_FUZZ)
  find_package(benchmark QUIET)
  add_subdirectory(bench)
endif()

# The default ontology (with its calibration) and the example ontologies, the
# bundled sample clip to try it on, and the docs.
install(DIRECTORY config/ DESTINATION ${MONOCLE_INSTALL_SHAREDIR}/config COMPONENT runtime)
install(DIRECTORY tests/data/sample/ DESTINATION ${MONOCLE_INSTALL_SHAREDIR}/sample
  COMPONENT runtime)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

include(cmake/Packaging.cmake)
