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

# below_v1/: tables and descriptors whose struct_size is below revision 1's.
monocle_frozen_v1_plugin(monocle_agent_below_v1_table below_v1 below_v1_plugin.cpp)
target_compile_definitions(monocle_agent_below_v1_table PRIVATE BELOW_V1_TABLE)
monocle_frozen_v1_plugin(monocle_agent_below_v1_descriptor below_v1 below_v1_plugin.cpp)
target_compile_definitions(monocle_agent_below_v1_descriptor PRIVATE BELOW_V1_DESCRIPTOR)

# The grown build: a copy of the current sdk/include in which every growable
# struct has one more trailing member (a future revision), generated at
# configure time, and test_abi_growth, which compiles the host's
# plugin-loading roles from source against it. The grown folder is the only
# place monocle/*.h are found (sdk/include is not on the path and no host
# library is linked), so no object in the executable sees the smaller structs.
include(${CMAKE_CURRENT_SOURCE_DIR}/GrowHeaders.cmake)
set(MONOCLE_GROWN_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/grown/include)
monocle_grow_abi_headers(${CMAKE_SOURCE_DIR}/sdk/include ${MONOCLE_GROWN_INCLUDE_DIR})

monocle_add_test(${CMAKE_CURRENT_SOURCE_DIR}/test_abi_growth.cpp
                 spdlog::spdlog nlohmann_json::nlohmann_json Boost::filesystem ${CMAKE_DL_LIBS})
target_include_directories(test_abi_growth BEFORE PRIVATE ${MONOCLE_GROWN_INCLUDE_DIR})
# The roles AgentInstance and PluginLibrary::load need, compiled again here
# (ontology only for its header: AgentSettings).
foreach(_role base plugin isolation messages agent)
  file(GLOB _role_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/${_role}/src/*.cpp)
  target_sources(test_abi_growth PRIVATE ${_role_sources})
  target_include_directories(test_abi_growth PRIVATE ${CMAKE_SOURCE_DIR}/core/${_role}/include)
endforeach()
target_include_directories(test_abi_growth PRIVATE ${CMAKE_SOURCE_DIR}/core/ontology/include)
# What core/CMakeLists.txt gives the base role.
target_compile_definitions(test_abi_growth PRIVATE
  MONOCLE_LIBDIR_TO_BINDIR="${MONOCLE_LIBDIR_TO_BINDIR}")
add_dependencies(test_abi_growth monocle_test_plugins)
