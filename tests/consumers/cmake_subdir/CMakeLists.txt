# Consumer: a firmware-style CMake project that pulls the core in with
# add_subdirectory() on the repository and runs the golden vectors.
#
#   cmake -S tests/consumers/cmake_subdir -B build/consumers/cmake_subdir
#   cmake --build build/consumers/cmake_subdir && ctest --test-dir build/consumers/cmake_subdir
cmake_minimum_required(VERSION 3.16)
project(aoa3d_consumer_subdir LANGUAGES C)

include(../golden_runner.cmake)
add_subdirectory("${AOA3D_ROOT}" aoa3d)

# Both names the documentation promises.
foreach(name aoa3d aoa3d::aoa3d)
  if(NOT TARGET ${name})
    message(FATAL_ERROR "add_subdirectory(aoa3d) did not define target ${name}")
  endif()
endforeach()

aoa3d_add_golden_test(aoa3d::aoa3d)
