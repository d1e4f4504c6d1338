# The ABI's growth rule, proven (docs/abi.md, "Evolving the ABI").
#
# v1/include is the revision-1 ABI and SDK helper, frozen. Fixture plugins
# built against it (and nothing of sdk/include) stand for every plugin already
# shipped: the normal host must keep loading and running them.
set(MONOCLE_ABI_V1_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/v1/include)

# monocle_frozen_v1_plugin(<target> <case> <source>...): a plugin built like
# monocle_add_agent() builds one, against the frozen revision-1 headers, into
# ${MONOCLE_TEST_PLUGIN_DIR}/<case>.
function(monocle_frozen_v1_plugin target case)
  monocle_add_agent(${target} SOURCES ${ARGN} SDK_INCLUDE_DIR ${MONOCLE_ABI_V1_INCLUDE_DIR}
                    OUTPUT_DIR ${MONOCLE_TEST_PLUGIN_DIR}/${case})
  add_dependencies(monocle_test_plugins ${target})
endfunction()

# frozen_v1/: a real agent (obstacle, confidence, TTC, region, values,
# messages, logging) as a revision-1 plugin.
monocle_frozen_v1_plugin(monocle_agent_frozen_v1 frozen_v1 frozen_v1_agent.cpp)

# The frozen plugin dropped in beside the shipped agents, enabled in a YAML
# file, through the real binary.
add_test(NAME AbiGrowth.FrozenV1PluginRunsBesideTheShippedAgents
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/frozen_v1_end_to_end.sh $<TARGET_FILE:monocle>
          ${MONOCLE_PLUGIN_OUTPUT_DIR} $<TARGET_FILE:monocle_agent_frozen_v1>
          ${CMAKE_SOURCE_DIR}/tests/data/sample/video.avi)
