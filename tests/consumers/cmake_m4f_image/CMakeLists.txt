# Consumer: a Cortex-M4F firmware built with CMake and
# cmake/arm-none-eabi-cortex-m4f.cmake that LINKS an image against the core
# and runs it under QEMU (mps2-an386, semihosting): the golden vectors,
# float32 (hardware FPU) and float64 (soft-float), the firmware example's
# runner (firmware_example/golden.c around tests/golden/golden_run.c).
# The board code is the firmware example's, not a copy: startup.c (vector
# table, FPU enable, .data/.bss), semihost.c (output, exit status),
# print.c, and the linker script mps2_an386.ld (+ mps2_sections.ld).
#
#   AOA3D_CONSUMER_CORE=subdir   add_subdirectory() on the repository
#   AOA3D_CONSUMER_CORE=package  find_package(aoa3d) from an install
#                                (CMAKE_PREFIX_PATH) of a cross build
#
#   cmake -S tests/consumers/cmake_m4f_image -B build/m4f-image \
#         -DCMAKE_TOOLCHAIN_FILE=$PWD/cmake/arm-none-eabi-cortex-m4f.cmake \
#         -DCMAKE_BUILD_TYPE=Release
#   cmake --build build/m4f-image && ctest --test-dir build/m4f-image -V
#
# Neither this file nor the image names libm: sqrtf (at -O0) and sqrt (the
# f64 functions; the M4F's FPU is single precision) must reach the link
# through aoa3d::aoa3d.
cmake_minimum_required(VERSION 3.16)
project(aoa3d_consumer_m4f_image LANGUAGES C)

include(../golden_runner.cmake)
set(AOA3D_CONSUMER_CORE subdir CACHE STRING
    "How the core is taken in: subdir (add_subdirectory) or package (find_package)")
if(AOA3D_CONSUMER_CORE STREQUAL "subdir")
  add_subdirectory("${AOA3D_ROOT}" aoa3d)
elseif(AOA3D_CONSUMER_CORE STREQUAL "package")
  aoa3d_find_installed_package()
else()
  message(FATAL_ERROR "AOA3D_CONSUMER_CORE must be subdir or package, got '${AOA3D_CONSUMER_CORE}'")
endif()
get_target_property(_libs aoa3d::aoa3d INTERFACE_LINK_LIBRARIES)
message(STATUS "aoa3d::aoa3d INTERFACE_LINK_LIBRARIES: ${_libs}")

set(_fw "${AOA3D_ROOT}/firmware_example")
aoa3d_golden_header(aoa3d::aoa3d)
add_executable(golden_image
  "${_fw}/golden.c" "${_fw}/print.c" "${_fw}/startup.c" "${_fw}/semihost.c"
  "${_aoa3d_consumers_dir}/max_uavs_check.c" "${AOA3D_GOLDEN_HEADER}")
set_target_properties(golden_image PROPERTIES SUFFIX .elf
  LINK_DEPENDS "${_fw}/mps2_an386.ld;${_fw}/mps2_sections.ld")
target_include_directories(golden_image PRIVATE
  "${_fw}" "${CMAKE_CURRENT_BINARY_DIR}/golden" "${AOA3D_ROOT}/tests/golden")
# a vendor's project-wide warning flags in CMAKE_C_FLAGS judge the core's
# files, not the image's (tests/consumers/fc_flags.py, route cmake)
if(AOA3D_RUNNER_NO_WARNINGS)
  target_compile_options(golden_image PRIVATE -w)
endif()
if(NOT AOA3D_EXPECTED_MAX_UAVS STREQUAL "")
  target_compile_definitions(golden_image PRIVATE
    AOA3D_EXPECTED_MAX_UAVS=${AOA3D_EXPECTED_MAX_UAVS})
endif()
# As firmware_example/meson.build links its images: startup.c is the start
# (no crt0), the board's script, -L for the script it INCLUDEs.
target_link_options(golden_image PRIVATE
  -nostartfiles "-T${_fw}/mps2_an386.ld" "-L${_fw}"
  "-Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/golden_image.map")
target_link_libraries(golden_image PRIVATE aoa3d::aoa3d)

find_program(AOA3D_QEMU qemu-system-arm)
if(NOT AOA3D_QEMU)
  message(FATAL_ERROR "qemu-system-arm not found: the image cannot be run")
endif()
add_test(NAME golden_qemu COMMAND "${AOA3D_QEMU}" -M mps2-an386 -nographic
  -monitor none -serial none -semihosting-config enable=on,target=native
  -kernel $<TARGET_FILE:golden_image>)
set_tests_properties(golden_qemu PROPERTIES TIMEOUT 300)
