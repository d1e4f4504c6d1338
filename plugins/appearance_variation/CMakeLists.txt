# appearance_variation agent: low gray-level entropy ahead means a close,
# feature-poor obstacle (docs/agents-appearance-variation.md).
monocle_add_builtin_agent(appearance_variation
  SOURCES appearance_variation_agent.cpp descriptor.cpp settings.cpp low_variation_region.cpp
  OPENCV core imgproc)
