# optical_flow agent: FAST corners tracked with pyramidal Lucas-Kanade; time to
# contact from the expansion of the flow field (docs/agents-optical-flow.md).
add_library(monocle_agent_optical_flow_impl STATIC
  descriptor.cpp
  settings.cpp
  texture_meter.cpp
  feature_tracker.cpp
  expansion_fit.cpp
  centre_votes.cpp
  flow_confidence.cpp
  optical_flow_agent.cpp)
target_include_directories(monocle_agent_optical_flow_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(monocle_agent_optical_flow_impl PRIVATE ${MONOCLE_WARNINGS})
target_link_libraries(monocle_agent_optical_flow_impl PUBLIC
  monocle::sdk opencv_core opencv_imgproc opencv_video opencv_features2d opencv_calib3d)

monocle_add_agent(monocle_agent_optical_flow SOURCES plugin.cpp
  LIBRARIES monocle_agent_optical_flow_impl)
