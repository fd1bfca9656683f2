# cmake -P firmware_footprint.cmake, from the firmware_footprint test
# (tests/firmware/CMakeLists.txt gives every -D below):
#
# 1. configures firmware/ in BINARY_DIR with the arm-none-eabi toolchain file
#    and the host's borg-gen, and builds it: any heap use fails that link;
# 2. builds heap_probe, which allocates, and requires that link to fail with
#    "undefined reference to `__wrap_...'" (the heap guard works);
# 3. measures tick.cpp's object and firmware.elf (arm-none-eabi-size -A) and
#    the executive (arm-none-eabi-nm -S firmware::exec), prints them, and
#    fails if tick.cpp's .text >= TEXT_LIMIT or the borg state (tick.cpp's
#    .data + .bss, plus the executive) >= STATE_LIMIT.
cmake_minimum_required(VERSION 3.25)

foreach(v SIZE NM TEXT_LIMIT STATE_LIMIT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "firmware_footprint: -D${v}=... is missing")
  endif()
endforeach()

# ---------------------------------------------------------------- 1. configure and build
include("${CMAKE_CURRENT_LIST_DIR}/firmware_configure.cmake")
borg_firmware_configure(firmware_footprint)

execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY_DIR}" --parallel 2
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  string(FIND "${out}" "undefined reference to `__wrap_" heap)
  if(heap GREATER -1)
    message(FATAL_ERROR "firmware_footprint: the firmware allocates: malloc or operator new is used "
                        "(the heap guard makes each use an undefined reference to `__wrap_<symbol>'):\n${out}")
  endif()
  message(FATAL_ERROR "firmware_footprint: building the firmware for arm-none-eabi failed:\n${out}")
endif()

include("${BINARY_DIR}/firmware_files.cmake")  # FIRMWARE_TICK_OBJECT, FIRMWARE_ELF
foreach(f IN ITEMS "${FIRMWARE_TICK_OBJECT}" "${FIRMWARE_ELF}")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "firmware_footprint: the build made no ${f}")
  endif()
endforeach()

# ---------------------------------------------------------------- 2. the heap guard
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY_DIR}" --target heap_probe
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "firmware_footprint: heap_probe linked, but it allocates with new and malloc: "
                      "the heap guard (-Wl,--wrap=...) does not work:\n${out}")
endif()
foreach(symbol IN ITEMS malloc _Znwj)
  string(FIND "${out}" "undefined reference to `__wrap_${symbol}'" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "firmware_footprint: heap_probe failed, but not with "
                        "\"undefined reference to `__wrap_${symbol}'\" (the heap guard's error):\n${out}")
  endif()
endforeach()
message(STATUS "heap guard: heap_probe (new int, malloc) does not link: undefined reference to `__wrap__Znwj', `__wrap_malloc'")

# ---------------------------------------------------------------- 3. the sizes
# sections(<file> <prefix>): <prefix>_text, _rodata, _data, _bss, _other
# (other allocated sections: vector table, init_array, exidx), in bytes.
function(sections file prefix)
  execute_process(COMMAND "${SIZE}" -A -d "${file}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "firmware_footprint: ${SIZE} -A ${file} failed: ${err}")
  endif()
  foreach(k text rodata data bss other)
    set(${k} 0)
  endforeach()
  string(REPLACE "\n" ";" lines "${out}")
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "^(\\.[^ \t]*)[ \t]+([0-9]+)[ \t]+([0-9]+)")
      continue()
    endif()
    set(name "${CMAKE_MATCH_1}")
    set(bytes "${CMAKE_MATCH_2}")
    if(name MATCHES "^\\.text")
      math(EXPR text "${text} + ${bytes}")
    elseif(name MATCHES "^\\.rodata")
      math(EXPR rodata "${rodata} + ${bytes}")
    elseif(name MATCHES "^\\.data")
      math(EXPR data "${data} + ${bytes}")
    elseif(name MATCHES "^\\.bss")
      math(EXPR bss "${bss} + ${bytes}")
    elseif(name MATCHES "^\\.(isr_vector|init_array|preinit_array|ARM\\.exidx|ARM\\.extab)")
      math(EXPR other "${other} + ${bytes}")
    endif()  # not loaded: .comment, .ARM.attributes, .debug_*, .group
  endforeach()
  foreach(k text rodata data bss other)
    set(${prefix}_${k} ${${k}} PARENT_SCOPE)
  endforeach()
endfunction()

sections("${FIRMWARE_TICK_OBJECT}" tick)
sections("${FIRMWARE_ELF}" image)

execute_process(COMMAND "${NM}" -S -C --defined-only "${FIRMWARE_ELF}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "firmware_footprint: ${NM} -S ${FIRMWARE_ELF} failed: ${err}")
endif()
if(NOT out MATCHES "(^|\n)[0-9a-fA-F]+ ([0-9a-fA-F]+) [bBdD] firmware::exec\n")
  message(FATAL_ERROR "firmware_footprint: no object firmware::exec (the executive) in ${FIRMWARE_ELF}")
endif()
math(EXPR executive_size "0x${CMAKE_MATCH_2}")

math(EXPR tick_state "${tick_data} + ${tick_bss}")
math(EXPR borg_state "${tick_state} + ${executive_size}")
math(EXPR image_flash "${image_text} + ${image_rodata} + ${image_data} + ${image_other}")
math(EXPR image_ram "${image_data} + ${image_bss}")

function(cell out value)
  string(LENGTH "${value}" n)
  set(pad "")
  if(n LESS 9)
    math(EXPR k "9 - ${n}")
    string(REPEAT " " ${k} pad)
  endif()
  set(${out} "${pad}${value}" PARENT_SCOPE)
endfunction()
foreach(p tick image)
  foreach(k text rodata data bss)
    cell(${p}_${k}_c "${${p}_${k}}")
  endforeach()
endforeach()
cell(executive_c "${executive_size}")
cell(borg_state_c "${borg_state}")

message("
borg firmware footprint, Cortex-M4 (-Os, no exceptions, no RTTI, newlib nano), bytes:
                             .text  .rodata    .data     .bss
  tick.cpp object        ${tick_text_c}${tick_rodata_c}${tick_data_c}${tick_bss_c}   (the tick code)
  firmware.elf           ${image_text_c}${image_rodata_c}${image_data_c}${image_bss_c}   (flash ${image_flash}, RAM ${image_ram} without the stack)
  sizeof(executive)      ${executive_c}   (firmware::exec, borg::executive<robot::walk_and_grab, firmware::body>)
  borg state             ${borg_state_c}   (tick.cpp's .data + .bss: ${tick_state}, and the executive)
limits: tick.cpp's .text < ${TEXT_LIMIT}, borg state < ${STATE_LIMIT}
")

set(failures "")
if(tick_text GREATER_EQUAL TEXT_LIMIT)
  math(EXPR over "${tick_text} - ${TEXT_LIMIT}")
  string(APPEND failures "\n  the tick code is too big: tick.cpp's .text is ${tick_text} bytes, "
                         "${over} over the limit of ${TEXT_LIMIT} (it must stay below)")
endif()
if(borg_state GREATER_EQUAL STATE_LIMIT)
  math(EXPR over "${borg_state} - ${STATE_LIMIT}")
  string(APPEND failures "\n  the borg state is too big: ${borg_state} bytes (the executive ${executive_size}, "
                         "tick.cpp's .data + .bss ${tick_state}), ${over} over the limit of ${STATE_LIMIT} "
                         "(it must stay below)")
endif()
if(failures)
  message(FATAL_ERROR "firmware_footprint: over the limit:${failures}")
endif()
