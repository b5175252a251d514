# The golden-vector program every CMake consumer builds against the core,
# and its test.  Included by cmake_subdir/ and cmake_package/.
#
# AOA3D_GOLDEN_RUNNER: the runner's source (reads tests/golden/*.txt,
#   prints "test_golden: N passed, M failed", exits non-zero on a mismatch).
# AOA3D_EXPECTED_MAX_UAVS: if set, the build fails unless the runner sees
#   exactly this AOA_MAX_UAVS through the target (max_uavs_check.c).
# AOA3D_RUNNER_NO_WARNINGS: compile the runner with -w, so that a foreign
#   warning set under test (tests/consumers/flag_matrix.sh) judges the
#   core's sources only, not the test program's.
get_filename_component(AOA3D_ROOT "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
set(_aoa3d_consumers_dir "${CMAKE_CURRENT_LIST_DIR}")

set(AOA3D_GOLDEN_RUNNER "${AOA3D_ROOT}/tests/c/test_golden.c" CACHE FILEPATH
    "Source of the golden-vector runner")
set(AOA3D_GOLDEN_DIR "${AOA3D_ROOT}/tests/golden" CACHE PATH
    "Directory of the golden vector files")
set(AOA3D_EXPECTED_MAX_UAVS "" CACHE STRING
    "AOA_MAX_UAVS the runner must see (empty: not checked)")
option(AOA3D_RUNNER_NO_WARNINGS "Compile the golden runner with -w" OFF)
enable_testing()

function(aoa3d_add_golden_test core_target)
  add_executable(golden_runner "${AOA3D_GOLDEN_RUNNER}"
                               "${_aoa3d_consumers_dir}/max_uavs_check.c")
  target_link_libraries(golden_runner PRIVATE ${core_target})
  if(NOT AOA3D_EXPECTED_MAX_UAVS STREQUAL "")
    target_compile_definitions(golden_runner PRIVATE
      AOA3D_EXPECTED_MAX_UAVS=${AOA3D_EXPECTED_MAX_UAVS})
  endif()
  if(AOA3D_RUNNER_NO_WARNINGS)
    target_compile_options(golden_runner PRIVATE -w)
  endif()
  add_test(NAME golden COMMAND golden_runner "${AOA3D_GOLDEN_DIR}")
endfunction()
