# A unit compiled for one instruction set (batch/kernels_<isa>.cpp, refine/refine_tiny_avx2.cpp) must not define
# a weak symbol that another unit may define too: the linker keeps one copy of such an inline
# function for the whole library, and an AVX-512 copy kept for the baseline's callers would fault on
# an older CPU. Every weak or unique symbol of these units must name its unit's own namespace.
# Usage: cmake -DNM=<nm> -DOBJECTS="<object;...>" -P check_isa_objects.cmake
set(checked 0)
foreach(obj IN LISTS OBJECTS)
  get_filename_component(name "${obj}" NAME)
  if(NOT name MATCHES "(_simd128|_avx2|_avx512|_avx512_256)\\.cpp\\.o(bj)?$")
    continue()
  endif()
  execute_process(COMMAND "${NM}" -C --defined-only "${obj}" OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} failed on ${obj}")
  endif()
  string(REPLACE "\n" ";" lines "${symbols}")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[0-9a-f]+ [WVu] (.*)$")
      set(symbol "${CMAKE_MATCH_1}")
      if(NOT symbol MATCHES "hal_poly4_|poly4_avx2_" AND NOT symbol STREQUAL "DW.ref.__gxx_personality_v0")
        message(FATAL_ERROR "${name} defines the shared weak symbol '${symbol}': an instruction-set unit "
                            "must keep its inline code in its own namespace")
      endif()
    endif()
  endforeach()
  math(EXPR checked "${checked} + 1")
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "no instruction-set object among: ${OBJECTS}")
endif()
message(STATUS "${checked} instruction-set objects define no shared weak symbol")
