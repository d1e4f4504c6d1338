# appearance_variation agent: a plain surface ahead and how near it is
# (docs/agents-appearance-variation.md).
monocle_add_builtin_agent(appearance_variation
  SOURCES appearance_variation_agent.cpp descriptor.cpp settings.cpp low_variation_region.cpp
    cell_statistics.cpp
    floor_contact.cpp surface_track.cpp
  OPENCV core imgproc)
