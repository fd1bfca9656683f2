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

# borg_pioneer_config(<prefix> <out-var>)
#
# The keys of one Pioneer among several: writes, at configure time, a copy of
# the Pioneer body's [memory] fragment (${BORG_PIONEER_CONFIG}, that is
# config/pioneer.config) with <prefix> before every key name, and sets
# <out-var> to its path, to pass to borg_generate beside your config:
#
#   borg_pioneer_config(left. LEFT_CONFIG)      # left.robot.x, ... (C++ mem::left_robot_x)
#   borg_pioneer_config(right. RIGHT_CONFIG)
#   borg_generate(TARGET app CONFIG behaviors.config ${LEFT_CONFIG} ${RIGHT_CONFIG})
#
# The body writes them when its Pioneers have the same prefixes in C++
# (borg::body::robot_keys<"left.", "right.">, include/borg/body/robot_keys.hpp).
# <prefix> is one or more names each followed by '.'. The copy is
# ${CMAKE_CURRENT_BINARY_DIR}/borg_pioneer/<prefix>pioneer.config, rewritten
# only when its text changes; CMake configures again when the fragment does.
function(borg_pioneer_config prefix out_var)
  if(ARGC GREATER 2)
    message(FATAL_ERROR "borg_pioneer_config: unknown arguments: ${ARGN}; it takes <prefix> <out-var>")
  endif()
  if(NOT prefix MATCHES "^([A-Za-z_][A-Za-z0-9_]*\\.)+$")
    message(FATAL_ERROR "borg_pioneer_config: the key prefix '${prefix}' is not one or more names each "
                        "followed by '.' (e.g. 'left.', which makes left.robot.x)")
  endif()
  if(NOT BORG_PIONEER_CONFIG OR NOT EXISTS "${BORG_PIONEER_CONFIG}")
    message(FATAL_ERROR "borg_pioneer_config: BORG_PIONEER_CONFIG, the Pioneer's [memory] fragment "
                        "(config/pioneer.config), is not set or does not exist: '${BORG_PIONEER_CONFIG}'")
  endif()
  file(READ "${BORG_PIONEER_CONFIG}" text)
  # Every line is blank, a comment, the [memory] table or a quoted key:
  # anything else would keep its name unprefixed and clash with the next copy.
  string(REGEX MATCH "(^|\n)[ \t]*[^\n \t#\"[][^\n]*" unquoted "${text}")
  if(unquoted)
    string(STRIP "${unquoted}" unquoted)
    message(FATAL_ERROR "borg_pioneer_config: ${BORG_PIONEER_CONFIG}: a line that is not a quoted key "
                        "(\"robot.x\" = ...), a comment or [memory]: '${unquoted}'")
  endif()
  string(REGEX MATCHALL "\n[ \t]*\"" keys "\n${text}")
  list(LENGTH keys count)
  if(count EQUAL 0)
    message(FATAL_ERROR "borg_pioneer_config: ${BORG_PIONEER_CONFIG} declares no key")
  endif()
  string(REGEX REPLACE "\n([ \t]*)\"" "\n\\1\"${prefix}" prefixed "\n${text}")
  string(SUBSTRING "${prefixed}" 1 -1 prefixed)
  set(prefixed "# ${BORG_PIONEER_CONFIG} with every key after '${prefix}' (borg_pioneer_config): do not edit.\n${prefixed}")
  set(out "${CMAKE_CURRENT_BINARY_DIR}/borg_pioneer/${prefix}pioneer.config")
  set(old "")
  if(EXISTS "${out}")
    file(READ "${out}" old)
  endif()
  if(NOT old STREQUAL prefixed)
    file(WRITE "${out}" "${prefixed}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${BORG_PIONEER_CONFIG}")
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()
