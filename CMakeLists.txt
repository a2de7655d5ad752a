cmake_minimum_required(VERSION 3.18)
project(xstiff VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(XSTIFF_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
if(XSTIFF_SANITIZE)
  # no recovery: undefined behaviour fails the run instead of printing and going on
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

# fuzz/: libFuzzer targets (docs/fuzzing.md). libFuzzer ships with clang only. Everything in
# this build is instrumented for coverage and the sanitizers; only the fuzzer links libFuzzer.
option(XSTIFF_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(XSTIFF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "XSTIFF_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)

find_package(mujoco REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian installs ipopt.pc under /usr/lib/pkgconfig
set(ENV{PKG_CONFIG_PATH} "/usr/lib/pkgconfig:$ENV{PKG_CONFIG_PATH}")
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

# lib/: the library, one folder per concern; every .cc in it belongs to it.
file(GLOB_RECURSE XSTIFF_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/*.cc)
add_library(xstiff STATIC ${XSTIFF_LIB_SOURCES})
target_include_directories(xstiff PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(xstiff PUBLIC mujoco::mujoco Eigen3::Eigen yaml-cpp
                      nlohmann_json::nlohmann_json Threads::Threads
                      PkgConfig::IPOPT PkgConfig::OSMESA PkgConfig::LIBPNG)
target_link_libraries(xstiff PUBLIC ${CMAKE_DL_LIBS})
target_compile_definitions(xstiff PUBLIC XSTIFF_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           XSTIFF_VERSION="${PROJECT_VERSION}")

# app/: the thin xstiff CLI.
file(GLOB XSTIFF_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cc)
add_executable(xstiff_cli ${XSTIFF_APP_SOURCES})
set_target_properties(xstiff_cli PROPERTIES OUTPUT_NAME xstiff)
target_link_libraries(xstiff_cli PRIVATE xstiff CLI11::CLI11)

# tests/: one GoogleTest binary, every *_test.cc.
enable_testing()
find_package(GTest REQUIRED)
file(GLOB XSTIFF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*_test.cc)
add_executable(xstiff_tests ${XSTIFF_TEST_SOURCES})
target_link_libraries(xstiff_tests PRIVATE xstiff GTest::gtest GTest::gtest_main)
target_compile_definitions(xstiff_tests PRIVATE
  XSTIFF_CLI="$<TARGET_FILE:xstiff_cli>")
add_dependencies(xstiff_tests xstiff_cli)
include(GoogleTest)
gtest_discover_tests(xstiff_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                     DISCOVERY_TIMEOUT 60)

# bench/: Google Benchmark binaries (ratios against a bare step measured in the same run).
find_package(benchmark QUIET)
file(GLOB XSTIFF_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cc)
if(benchmark_FOUND AND XSTIFF_BENCH_SOURCES)
  add_executable(xstiff_bench ${XSTIFF_BENCH_SOURCES})
  target_link_libraries(xstiff_bench PRIVATE xstiff benchmark::benchmark)
endif()

if(XSTIFF_FUZZ)
  add_executable(scenario_loader_fuzzer ${CMAKE_SOURCE_DIR}/fuzz/scenario_loader_fuzzer.cc)
  target_link_libraries(scenario_loader_fuzzer PRIVATE xstiff)
  target_link_options(scenario_loader_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
