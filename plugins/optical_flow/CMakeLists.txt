# optical_flow agent: FAST corners tracked with pyramidal Lucas-Kanade; time to
# contact from the expansion of the flow field (docs/agents-optical-flow.md).
monocle_add_builtin_agent(optical_flow
  SOURCES descriptor.cpp settings.cpp texture_meter.cpp feature_tracker.cpp expansion_fit.cpp
          expanding_regions.cpp track_anchors.cpp floor_speed.cpp
          centre_votes.cpp flow_confidence.cpp tracking_image.cpp optical_flow_agent.cpp
  OPENCV core imgproc video features2d calib3d)
