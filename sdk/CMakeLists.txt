# The SDK is the only thing a plugin needs: the C ABI headers, the header-only
# C++ helper and the CMake function that builds a well-formed plugin.
add_library(monocle_sdk INTERFACE)
add_library(monocle::sdk ALIAS monocle_sdk)
target_include_directories(monocle_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/MonocleAgent.cmake)
