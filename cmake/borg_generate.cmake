# borg_generate(TARGET <target> CONFIG <behaviors.config>
#               [NAMESPACE <ns>] [HEADER <name.hpp>] [DOT <file.dot>])
#
# Runs borg-gen on CONFIG at build time (again whenever CONFIG changes) and
# adds the generated header to TARGET: `#include "<HEADER>"` (by default the
# config's name with .hpp, e.g. behaviors.hpp). TARGET is linked to borg::borg.
function(borg_generate)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "TARGET;CONFIG;NAMESPACE;HEADER;DOT" "")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "borg_generate: unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_TARGET OR NOT ARG_CONFIG)
    message(FATAL_ERROR "borg_generate: TARGET and CONFIG are required")
  endif()
  if(NOT TARGET ${ARG_TARGET})
    message(FATAL_ERROR "borg_generate: '${ARG_TARGET}' is not a target")
  endif()
  if(NOT TARGET borg::borg-gen)
    message(FATAL_ERROR "borg_generate: borg::borg-gen is not known; find_package(borg) first")
  endif()
  get_filename_component(config "${ARG_CONFIG}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${config}")
    message(FATAL_ERROR "borg_generate: config file ${config} does not exist")
  endif()
  if(NOT ARG_HEADER)
    get_filename_component(stem "${config}" NAME_WE)
    set(ARG_HEADER "${stem}.hpp")
  endif()
  set(outdir "${CMAKE_CURRENT_BINARY_DIR}/borg_generated/${ARG_TARGET}")
  set(header "${outdir}/${ARG_HEADER}")
  set(args "${config}" -o "${header}")
  if(ARG_NAMESPACE)
    list(APPEND args --namespace "${ARG_NAMESPACE}")
  endif()
  set(outputs "${header}")
  if(ARG_DOT)
    get_filename_component(dot "${ARG_DOT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
    list(APPEND args --dot "${dot}")
    list(APPEND outputs "${dot}")
  endif()
  file(MAKE_DIRECTORY "${outdir}")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND borg::borg-gen ${args}
    DEPENDS "${config}" borg::borg-gen
    COMMENT "borg-gen ${ARG_CONFIG}"
    VERBATIM)
  target_sources(${ARG_TARGET} PRIVATE "${header}")
  target_include_directories(${ARG_TARGET} PRIVATE "${outdir}")
  target_link_libraries(${ARG_TARGET} PRIVATE borg::borg)
endfunction()
