# appearance_distance agent: learns, while the robot moves, to tell the
# distance ahead from appearance alone, taught by the other agents' distances
# on the message space (docs/agents-appearance-distance.md).
monocle_add_builtin_agent(appearance_distance
  SOURCES descriptor.cpp settings.cpp appearance_features.cpp feature_history.cpp
          exemplar_model.cpp held_out_error.cpp teacher_inbox.cpp learned_state.cpp
          appearance_distance_agent.cpp
  OPENCV core imgproc)
