# Helpers shared by the shipped agents: the descriptor skeleton (all three)
# and, for the surface-appearance agents (appearance_variation,
# floor_detection), histogram entropy, the reduced working image, camera
# orientation and confidence shaping, and the Theil-Sen line of their
# distance tracks (theil_sen.hpp, median.hpp: header only). Only sdk/ and
# OpenCV, like any plugin.
add_library(monocle_plugin_common STATIC
  entropy.cpp
  floor_geometry.cpp
  working_image.cpp)
target_include_directories(monocle_plugin_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(monocle_plugin_common PRIVATE ${MONOCLE_WARNINGS})
target_link_libraries(monocle_plugin_common PUBLIC monocle::sdk opencv_core opencv_imgproc)
