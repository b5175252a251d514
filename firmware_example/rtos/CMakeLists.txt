# The FreeRTOS example (rtos_main.c) built with the project's CMake package
# under cmake/arm-none-eabi-cortex-m4f.cmake; the Makefile next to this
# file builds the same image with aoa3d.mk.  The board code is the
# firmware example's (startup.c, semihost.c, print.c, mps2_an386.ld); the
# kernel is the vendored FreeRTOS-Kernel/ (VENDORED.md), for this example
# only: the library itself has no third-party dependency.
#
#   cmake -S firmware_example/rtos -B build/rtos-cmake \
#         -DCMAKE_TOOLCHAIN_FILE=$PWD/cmake/arm-none-eabi-cortex-m4f.cmake \
#         -DCMAKE_BUILD_TYPE=Release
#   cmake --build build/rtos-cmake && ctest --test-dir build/rtos-cmake -V
#
# AOA3D_CONSUMER_CORE=subdir (default: add_subdirectory() on the
# repository) or package (find_package(aoa3d) from CMAKE_PREFIX_PATH).
cmake_minimum_required(VERSION 3.16)
project(aoa3d_freertos_example LANGUAGES C)

include(../../tests/consumers/golden_runner.cmake)
set(AOA3D_CONSUMER_CORE subdir CACHE STRING
    "How the core is taken in: subdir (add_subdirectory) or package (find_package)")
if(AOA3D_CONSUMER_CORE STREQUAL "subdir")
  add_subdirectory("${AOA3D_ROOT}" aoa3d)
elseif(AOA3D_CONSUMER_CORE STREQUAL "package")
  aoa3d_find_installed_package()
else()
  message(FATAL_ERROR "AOA3D_CONSUMER_CORE must be subdir or package, got '${AOA3D_CONSUMER_CORE}'")
endif()

set(_fw "${AOA3D_ROOT}/firmware_example")
set(_kernel "${CMAKE_CURRENT_SOURCE_DIR}/FreeRTOS-Kernel")

# The kernel as vendored, unchanged (its own warnings are not this
# example's to fix), with this example's FreeRTOSConfig.h.
add_library(freertos_kernel STATIC
  "${_kernel}/tasks.c" "${_kernel}/list.c" "${_kernel}/queue.c"
  "${_kernel}/portable/GCC/ARM_CM4F/port.c")
target_include_directories(freertos_kernel PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}" "${_kernel}/include"
  "${_kernel}/portable/GCC/ARM_CM4F")
target_compile_options(freertos_kernel PRIVATE -w)

aoa3d_golden_header(aoa3d::aoa3d)
add_executable(rtos_image
  rtos_main.c "${_fw}/startup.c" "${_fw}/semihost.c" "${_fw}/print.c"
  "${AOA3D_GOLDEN_HEADER}")
set_target_properties(rtos_image PROPERTIES SUFFIX .elf C_STANDARD 99
  LINK_DEPENDS "${_fw}/mps2_an386.ld;${_fw}/mps2_sections.ld")
target_include_directories(rtos_image PRIVATE
  "${_fw}" "${CMAKE_CURRENT_BINARY_DIR}/golden" "${AOA3D_ROOT}/tests/golden")
# -fstack-usage: rtos_main.c.su gives the solver tasks' own frames, which
# rtos_stacks.py adds to the core's.
target_compile_options(rtos_image PRIVATE -Wall -Wextra -fstack-usage)
target_link_options(rtos_image PRIVATE
  -nostartfiles "-T${_fw}/mps2_an386.ld" "-L${_fw}"
  "-Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/rtos_image.map")
target_link_libraries(rtos_image PRIVATE freertos_kernel aoa3d::aoa3d)

find_program(AOA3D_QEMU qemu-system-arm)
if(NOT AOA3D_QEMU)
  message(FATAL_ERROR "qemu-system-arm not found: the image cannot be run")
endif()
# -icount: virtual time counts instructions, so the tick lands at the same
# instructions on every run (the high-water marks are reproducible).
add_test(NAME rtos_qemu COMMAND "${AOA3D_QEMU}" -M mps2-an386
  -icount shift=0,align=off,sleep=off -nographic -monitor none -serial none
  -semihosting-config enable=on,target=native
  -kernel $<TARGET_FILE:rtos_image>)
set_tests_properties(rtos_qemu PROPERTIES TIMEOUT 300)
