cmake_minimum_required(VERSION 3.20)
project(steadyturn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(NLopt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

# AddressSanitizer + UndefinedBehaviorSanitizer for everything, the test suite
# and the binary it runs included (docs/testing.md gives the one command).
# Any UB report fails the run instead of being printed and passed over.
option(STEADYTURN_SANITIZE "Build with ASan and UBSan" OFF)
if(STEADYTURN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Eigen reaches nearly every source file, the tests' included (through
# vehicle/rigid_body.hpp), and takes 1-2 s of CPU to parse in each
# (docs/build-time.md): each target parses it once, as a precompiled header.
# A precompiled header changes no generated code.
set(STEADYTURN_EIGEN_HEADERS <Eigen/Dense> <unsupported/Eigen/AutoDiff>)

add_subdirectory(src)

enable_testing()
add_subdirectory(tests)

find_package(benchmark QUIET)
if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
