# A complete agent plugin built outside the monocle tree. Against an installed
# monocle (the monocle-dev package, or `cmake --install` into a prefix):
#   cmake -S . -B build [-DCMAKE_PREFIX_PATH=/that/prefix]
#   cmake --build build
# or against a source tree's sdk/ alone:
#   cmake -S . -B build -DMONOCLE_SDK_DIR=/path/to/monocle/sdk
# then copy build/monocle_agent_edge_density.so into a plugin folder the host
# searches and add `edge_density:` under `agents:` in the ontology.
cmake_minimum_required(VERSION 3.25)
project(edge_density_agent LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(MONOCLE_SDK_DIR "" CACHE PATH "monocle's sdk/ folder (instead of an installed monocle)")
if(MONOCLE_SDK_DIR)
  if(NOT EXISTS "${MONOCLE_SDK_DIR}/cmake/MonocleAgent.cmake")
    message(FATAL_ERROR "MONOCLE_SDK_DIR must be monocle's sdk/ folder (got '${MONOCLE_SDK_DIR}')")
  endif()
  include(${MONOCLE_SDK_DIR}/cmake/MonocleAgent.cmake)
else()
  find_package(monocle 0.1 REQUIRED)
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
monocle_add_agent(monocle_agent_edge_density
  SOURCES edge_density_agent.cpp
  LIBRARIES opencv_core opencv_imgproc
  OUTPUT_DIR ${CMAKE_BINARY_DIR})
