# Fuzz harnesses: one folder per harness, <name>/Fuzz.cpp (LLVMFuzzerTestOneInput) and
# <name>/corpus/ (the seed corpus, checked in). docs/fuzzing.md explains how to run and extend them.
#
# - Normal build (any compiler): each harness is linked with ReplayMain.cpp into
#   fuzz_<name>_replay, and ctest runs it once over its corpus (test fuzz_replay.<name>, label
#   fuzz), checking each seed's outcome (accepted or rejected) against <name>/seeds.txt. No
#   libFuzzer needed.
# - MAPCOMM_FUZZ=ON (clang): each harness is linked with libFuzzer into fuzz_<name>, the whole
#   project being built with ASan + UBSan (top-level CMakeLists.txt); scripts/fuzz runs them.
#   ctest then replays the corpus with the libFuzzer binary (-runs=0).
set(MAPCOMM_FUZZ_CORE_LIBS mapcomm_core)
set(MAPCOMM_FUZZ_IO_LIBS mapcomm_io)
set(MAPCOMM_FUZZ_WIRE_LIBS mapcomm_transport fastcdr fastrtps)

set(MAPCOMM_FUZZ_TARGETS)
function(mapcomm_fuzz_harness name)
  if(MAPCOMM_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${name}/Fuzz.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_replay.${name} COMMAND ${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/${name}/corpus)
  else()
    set(target fuzz_${name}_replay)
    add_executable(${target} ${name}/Fuzz.cpp ReplayMain.cpp)
    add_test(NAME fuzz_replay.${name} COMMAND ${target} --expect ${CMAKE_CURRENT_SOURCE_DIR}/${name}/seeds.txt
             ${CMAKE_CURRENT_SOURCE_DIR}/${name}/corpus)
  endif()
  target_link_libraries(${target} PRIVATE ${ARGN})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${target} PRIVATE MAPCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # A replay is milliseconds per input; the timeout only catches a hang.
  set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
  set(MAPCOMM_FUZZ_TARGETS ${MAPCOMM_FUZZ_TARGETS} ${target} PARENT_SCOPE)
endfunction()

mapcomm_fuzz_harness(plan_body ${MAPCOMM_FUZZ_CORE_LIBS})
mapcomm_fuzz_harness(abstraction_payload ${MAPCOMM_FUZZ_CORE_LIBS})
mapcomm_fuzz_harness(codebook ${MAPCOMM_FUZZ_CORE_LIBS})
mapcomm_fuzz_harness(wire_hello ${MAPCOMM_FUZZ_WIRE_LIBS})
mapcomm_fuzz_harness(wire_abstraction ${MAPCOMM_FUZZ_WIRE_LIBS})
mapcomm_fuzz_harness(wire_plan ${MAPCOMM_FUZZ_WIRE_LIBS})
mapcomm_fuzz_harness(scenario_yaml ${MAPCOMM_FUZZ_IO_LIBS})
mapcomm_fuzz_harness(map_png ${MAPCOMM_FUZZ_IO_LIBS})

# `cmake --build <dir> --target mapcomm_fuzz` builds every harness and nothing else.
add_custom_target(mapcomm_fuzz DEPENDS ${MAPCOMM_FUZZ_TARGETS})

# The generator of the binary seeds (MakeSeeds.cpp); built only on request.
if(NOT MAPCOMM_FUZZ)
  add_executable(mapcomm_fuzz_seeds EXCLUDE_FROM_ALL MakeSeeds.cpp)
  target_link_libraries(mapcomm_fuzz_seeds PRIVATE mapcomm_transport mapcomm_io fastcdr fastrtps ${OpenCV_LIBS})
  target_compile_definitions(mapcomm_fuzz_seeds PRIVATE MAPCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
