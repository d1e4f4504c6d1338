# floor_detection agent: how far the floor ahead is free, at any pitch that
# shows it (docs/agents-floor-detection.md).
monocle_add_builtin_agent(floor_detection
  SOURCES descriptor.cpp settings.cpp cell_descriptors.cpp floor_exemplar_model.cpp
          cell_geometry.cpp free_space_scan.cpp floor_confidence.cpp contact_track.cpp
          contact_row.cpp           floor_detection_agent.cpp
  OPENCV core imgproc)
