# monocle_grow_abi_headers(<sdk include dir> <output include dir>)
#
# At configure time, writes a copy of the SDK headers (monocle/agent_abi.h,
# monocle/abi/*.h, monocle/sdk/*.hpp) in which every growable struct has one
# more trailing member, `uint64_t growth_probe`, and MONOCLE_ABI_VERSION is one more:
# the headers of a future revision. A host built against them must still load
# revision-1 plugins; an SDK agent built against them must cope with a
# revision-1 host. Each edit must find its anchor exactly once, so a header
# change that would make one miss stops the configure. A file is rewritten
# only when its content changes, so reconfiguring rebuilds nothing.

# Replaces the one occurrence of `anchor` in the variable `text_var`.
function(_monocle_grow_edit text_var header anchor replacement)
  string(FIND "${${text_var}}" "${anchor}" _first)
  string(FIND "${${text_var}}" "${anchor}" _last REVERSE)
  if(_first EQUAL -1 OR NOT _first EQUAL _last)
    message(FATAL_ERROR "monocle_grow_abi_headers: '${anchor}' must occur exactly once in "
                        "${header}; update tests/abi/GrowHeaders.cmake")
  endif()
  string(REPLACE "${anchor}" "${replacement}" _text "${${text_var}}")
  set(${text_var} "${_text}" PARENT_SCOPE)
  math(EXPR _count "${_monocle_grow_edits}+1")
  set(_monocle_grow_edits ${_count} PARENT_SCOPE)
endfunction()

function(monocle_grow_abi_headers sdk_include out_include)
  set(_probe "  uint64_t growth_probe; /* grown: not in revision 1 */\n")
  set(_monocle_grow_edits 0)
  file(GLOB_RECURSE _headers RELATIVE ${sdk_include} ${sdk_include}/monocle/*.h
       ${sdk_include}/monocle/*.hpp)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${CMAKE_CURRENT_FUNCTION_LIST_FILE})
  foreach(_header IN LISTS _headers)
    set(_in ${sdk_include}/${_header})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_in})
    file(READ ${_in} _text)
    if(_header STREQUAL "monocle/abi/version.h")
      # The revision after the current one.
      string(REGEX MATCH "#define MONOCLE_ABI_VERSION ([0-9]+)u" _line "${_text}")
      math(EXPR _next "${CMAKE_MATCH_1}+1")
      _monocle_grow_edit(_text ${_in} "${_line}"
        "#define MONOCLE_ABI_VERSION ${_next}u\n#define MONOCLE_ABI_GROWN_FOR_TESTS 1")
    elseif(_header STREQUAL "monocle/abi/image.h")
      _monocle_grow_edit(_text ${_in} "} monocle_frame;" "${_probe}} monocle_frame;")
    elseif(_header STREQUAL "monocle/abi/result.h")
      _monocle_grow_edit(_text ${_in} "} monocle_result;" "${_probe}} monocle_result;")
    elseif(_header STREQUAL "monocle/abi/message.h")
      _monocle_grow_edit(_text ${_in} "} monocle_message;" "${_probe}} monocle_message;")
    elseif(_header STREQUAL "monocle/abi/agent.h")
      _monocle_grow_edit(_text ${_in} "} monocle_agent_descriptor;"
                         "${_probe}} monocle_agent_descriptor;")
      _monocle_grow_edit(_text ${_in} "} monocle_agent_api;" "${_probe}} monocle_agent_api;")
    elseif(_header STREQUAL "monocle/abi/host.h")
      _monocle_grow_edit(_text ${_in} "(const monocle_host* self);\n};"
                         "(const monocle_host* self);\n${_probe}};")
    endif()
    set(_out ${out_include}/${_header})
    set(_old "")
    if(EXISTS ${_out})
      file(READ ${_out} _old)
    endif()
    if(NOT _old STREQUAL _text)
      file(WRITE ${_out} "${_text}")
    endif()
  endforeach()
  if(NOT _monocle_grow_edits EQUAL 7)
    message(FATAL_ERROR "monocle_grow_abi_headers: ${_monocle_grow_edits} of 7 edits applied")
  endif()
endfunction()
