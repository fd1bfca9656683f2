# borg_generate(TARGET <target> CONFIG <behaviors.config> [<more.config>...]
#               [NAMESPACE <ns>] [HEADER <name.hpp>] [DOT <file.dot>])
#
# Runs borg-gen on the CONFIG files (read as one config, e.g. your behaviors
# and a robot's [memory] fragment such as ${BORG_PIONEER_CONFIG}) at build
# time, again whenever one of them changes, and adds the generated header to
# TARGET: `#include "<HEADER>"` (by default the first config's name with
# .hpp, e.g. behaviors.hpp). TARGET is linked to borg::borg.
function(borg_generate)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "TARGET;NAMESPACE;HEADER;DOT" "CONFIG")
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
  set(configs "")
  foreach(c IN LISTS ARG_CONFIG)
    get_filename_component(c "${c}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT EXISTS "${c}")
      message(FATAL_ERROR "borg_generate: config file ${c} does not exist")
    endif()
    list(APPEND configs "${c}")
  endforeach()
  list(GET configs 0 config)
  if(NOT ARG_HEADER)
    get_filename_component(stem "${config}" NAME_WE)
    set(ARG_HEADER "${stem}.hpp")
  endif()
  set(outdir "${CMAKE_CURRENT_BINARY_DIR}/borg_generated/${ARG_TARGET}")
  set(header "${outdir}/${ARG_HEADER}")
  set(args ${configs} -o "${header}")
  if(ARG_NAMESPACE)
    list(APPEND args --namespace "${ARG_NAMESPACE}")
  endif()
  set(outputs "${header}")
  if(ARG_DOT)
    get_filename_component(dot "${ARG_DOT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
    list(APPEND args --dot "${dot}")
    list(APPEND outputs "${dot}")
  endif()
  # borg-gen writes into existing directories only (HEADER may be a/b.hpp).
  foreach(output IN LISTS outputs)
    get_filename_component(output_dir "${output}" DIRECTORY)
    file(MAKE_DIRECTORY "${output_dir}")
  endforeach()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND borg::borg-gen ${args}
    DEPENDS ${configs} borg::borg-gen
    COMMENT "borg-gen ${ARG_CONFIG}"
    VERBATIM)
  # CMake runs a custom command only for targets of the directory that adds
  # it. When TARGET was made in another directory, a target of this one runs
  # borg-gen and TARGET waits for it.
  get_target_property(target_dir ${ARG_TARGET} BINARY_DIR)
  if(NOT target_dir STREQUAL CMAKE_CURRENT_BINARY_DIR)
    string(MAKE_C_IDENTIFIER "${ARG_HEADER}" header_id)
    add_custom_target(${ARG_TARGET}_borg_generate_${header_id} DEPENDS ${outputs})
    add_dependencies(${ARG_TARGET} ${ARG_TARGET}_borg_generate_${header_id})
  endif()
  target_sources(${ARG_TARGET} PRIVATE "${header}")
  target_include_directories(${ARG_TARGET} PRIVATE "${outdir}")
  target_link_libraries(${ARG_TARGET} PRIVATE borg::borg)
endfunction()
