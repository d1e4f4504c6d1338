add_library(monocle_agent_floor_detection_impl STATIC
  descriptor.cpp
  settings.cpp
  cell_descriptors.cpp
  floor_exemplar_model.cpp
  floor_detection_agent.cpp)
target_include_directories(monocle_agent_floor_detection_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(monocle_agent_floor_detection_impl PRIVATE ${MONOCLE_WARNINGS})
target_link_libraries(monocle_agent_floor_detection_impl
  PUBLIC monocle::sdk monocle_plugin_common opencv_core opencv_imgproc)
monocle_add_agent(monocle_agent_floor_detection SOURCES plugin.cpp
  LIBRARIES monocle_agent_floor_detection_impl)
