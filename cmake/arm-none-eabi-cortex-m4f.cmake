# CMake toolchain file: Arm Cortex-M4F (single-precision FPU, hard-float
# ABI), bare metal, GNU Arm Embedded toolchain + newlib.  The same target
# as firmware_example/cross/cortex-m4f.ini.
#
#   cmake -S . -B build/m4f \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi-cortex-m4f.cmake
#
# The architecture flags go in CMAKE_C_FLAGS_INIT: add your own through
# the CFLAGS environment variable (combined with them) or with
# add_compile_options(); -DCMAKE_C_FLAGS=... on the command line REPLACES
# them and gives a soft-float Armv4T build.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar CACHE FILEPATH "archiver")
set(CMAKE_RANLIB arm-none-eabi-ranlib CACHE FILEPATH "ranlib")

set(AOA3D_M4F_ARCH "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${AOA3D_M4F_ARCH}")
# newlib-nano + stub syscalls, so that a test program links; a firmware
# image brings its own startup code and linker script.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${AOA3D_M4F_ARCH} -Wl,--gc-sections --specs=nano.specs --specs=nosys.specs")

# CMake's compiler check builds a library, not a program that would need
# a linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Look for programs on the host, for libraries and headers in the target's.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
