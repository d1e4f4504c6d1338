# floor_detection agent: what lies on the floor when the camera faces it
# (docs/agents-floor-detection.md).
monocle_add_builtin_agent(floor_detection
  SOURCES descriptor.cpp settings.cpp cell_descriptors.cpp floor_exemplar_model.cpp
          floor_detection_agent.cpp
  OPENCV core imgproc)
