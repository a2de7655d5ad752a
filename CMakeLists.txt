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
find_package(tinyxml2 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian installs ipopt.pc under /usr/lib/pkgconfig
set(ENV{PKG_CONFIG_PATH} "/usr/lib/pkgconfig:$ENV{PKG_CONFIG_PATH}")
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
# the paper-layout figures (plot/paper_plot.cc): PLplot with its cairo drivers
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
# the text of video frames (render/frame_font.cc), painted on the CPU (Debian libfreetype-dev)
find_package(Freetype REQUIRED)
# the window of `xstiff view` (Debian libglfw3-dev)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

# lib/: one static library per folder, in layers (docs/architecture.md). A folder links the
# folders it builds on, which all sit in lower layers, and sees only their headers: each library
# exports its folder alone, through build/layers/<folder>/<folder> -> lib/<folder>, so an include
# of a folder that is not below it fails to compile. tests/layers_test.cc checks the table.
function(xstiff_layer folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/${folder}/*.cc)
  add_library(xstiff_${folder} STATIC ${sources})
  set(root ${CMAKE_BINARY_DIR}/layers/${folder})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/lib/${folder} ${root}/${folder} SYMBOLIC)
  target_include_directories(xstiff_${folder} PUBLIC $<BUILD_INTERFACE:${root}>)
  target_link_libraries(xstiff_${folder} PUBLIC ${ARGN})
endfunction()

# layer 0
xstiff_layer(common mujoco::mujoco Eigen3::Eigen Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(xstiff_common PUBLIC $<BUILD_INTERFACE:XSTIFF_SOURCE_DIR="${CMAKE_SOURCE_DIR}">
                           $<BUILD_INTERFACE:XSTIFF_VERSION="${PROJECT_VERSION}">)
# layer 1
xstiff_layer(model xstiff_common)
xstiff_layer(dynamics xstiff_common)
xstiff_layer(record xstiff_common)
# layer 2
xstiff_layer(stiffness xstiff_model xstiff_dynamics)
# the plugin's public headers, <xstiff/stiffness.h> and <xstiff/stiffness_c.h> (include/)
target_include_directories(xstiff_stiffness PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>)
xstiff_layer(metrics xstiff_record xstiff_dynamics)
xstiff_layer(adapt xstiff_model xstiff_record tinyxml2::tinyxml2)
# the GL-free plot leaf: PLplot, no GL, OSMesa or MuJoCo rendering
xstiff_layer(plot xstiff_record PkgConfig::PLPLOT)
# layer 3
xstiff_layer(scenario xstiff_stiffness xstiff_metrics yaml-cpp)
xstiff_layer(render xstiff_model xstiff_record xstiff_plot PkgConfig::OSMESA PkgConfig::LIBPNG Freetype::Freetype)
# layer 4
xstiff_layer(sim xstiff_scenario xstiff_record)
xstiff_layer(robot xstiff_scenario)
xstiff_layer(interaction xstiff_scenario)
# layer 5
xstiff_layer(virtual xstiff_sim xstiff_robot xstiff_interaction)
xstiff_layer(ocp xstiff_sim PkgConfig::IPOPT)
# layer 6
xstiff_layer(run xstiff_sim xstiff_virtual xstiff_ocp nlohmann_json::nlohmann_json)
# layer 7
xstiff_layer(figures xstiff_run xstiff_render xstiff_plot)
# layer 8
xstiff_layer(output xstiff_figures nlohmann_json::nlohmann_json)
# layer 9
xstiff_layer(report xstiff_output)
xstiff_layer(viewer xstiff_output PkgConfig::GLFW)
# layer 10
xstiff_layer(batch xstiff_report)

# the whole library, for the CLI, the tests, the benchmarks and the fuzzer
add_library(xstiff INTERFACE)
target_link_libraries(xstiff INTERFACE xstiff_batch xstiff_adapt xstiff_viewer)

# `cmake --install`: the layers common, model, dynamics and stiffness as the stiffness plugin
# for other MuJoCo programs (cmake/install_plugin.cmake)
include(${CMAKE_SOURCE_DIR}/cmake/install_plugin.cmake)

# app/: the thin xstiff CLI.
file(GLOB XSTIFF_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cc)
add_executable(xstiff_cli ${XSTIFF_APP_SOURCES})
set_target_properties(xstiff_cli PROPERTIES OUTPUT_NAME xstiff)
target_link_libraries(xstiff_cli PRIVATE xstiff CLI11::CLI11)

# tests/: a GoogleTest binary per tier, each test a ctest labelled with its tier (docs/testing.md).
#   unit   tests/unit/<lib folder>/*_test.cc, laid out as lib/ is: in the test process only, no
#          file written, no process started. `ctest -L unit -j2`: about 10 s on two cores
#          (195 tests, docs/testing.md has the current count and time).
#   e2e    tests/e2e/*_test.cc: the CLI, batches, worker processes, files and renders on disk,
#          Xvfb, forked children.
#   paper  Cli.ShippedPaperScenariosPassCheck (e2e binary): every paper scenario through
#          `xstiff check`, about 74 s; CI gates the paper set in its `check scenarios` stage
#          instead, so scripts/test.sh runs `ctest -L 'unit|e2e'` (.ci/run).
# Both link tests/support/test_main.cc instead of gtest_main: it fails a test on any MuJoCo
# warning the test did not announce (tests/support/mujoco_warnings.h).
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
add_library(xstiff_test_support OBJECT ${CMAKE_SOURCE_DIR}/tests/support/test_main.cc
                                       ${CMAKE_SOURCE_DIR}/tests/support/mujoco_warnings.cc)
target_include_directories(xstiff_test_support PUBLIC ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(xstiff_test_support PUBLIC xstiff GTest::gtest)
# the CLI's path for test::RunCli (tests/support/test_support.h); only e2e tests run it
target_compile_definitions(xstiff_test_support PUBLIC XSTIFF_CLI="$<TARGET_FILE:xstiff_cli>")
foreach(tier unit e2e)
  file(GLOB_RECURSE XSTIFF_${tier}_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${tier}/*_test.cc)
  add_executable(xstiff_${tier}_tests ${XSTIFF_${tier}_SOURCES})
  target_link_libraries(xstiff_${tier}_tests PRIVATE xstiff_test_support)
endforeach()
add_dependencies(xstiff_e2e_tests xstiff_cli)
gtest_discover_tests(xstiff_unit_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit)
set(XSTIFF_PAPER_TEST Cli.ShippedPaperScenariosPassCheck)
gtest_discover_tests(xstiff_e2e_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     TEST_FILTER -${XSTIFF_PAPER_TEST} PROPERTIES LABELS e2e)
# COST: a full `ctest -j2` starts the longest test first instead of last (before ctest has timings)
gtest_discover_tests(xstiff_e2e_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     TEST_FILTER ${XSTIFF_PAPER_TEST} PROPERTIES LABELS paper COST 1000)

# bench/: Google Benchmark binaries (ratios against a bare step measured in the same run).
find_package(benchmark QUIET)
file(GLOB XSTIFF_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cc)
if(benchmark_FOUND AND XSTIFF_BENCH_SOURCES)
  add_executable(xstiff_bench ${XSTIFF_BENCH_SOURCES})
  target_link_libraries(xstiff_bench PRIVATE xstiff benchmark::benchmark)
endif()

if(XSTIFF_FUZZ)
  # cli_fuzzer runs the CLI in-process: app/ without its main()
  set(XSTIFF_CLI_FUZZ_SOURCES ${XSTIFF_APP_SOURCES})
  list(FILTER XSTIFF_CLI_FUZZ_SOURCES EXCLUDE REGEX "/app/main\\.cc$")
  add_executable(scenario_loader_fuzzer ${CMAKE_SOURCE_DIR}/fuzz/scenario_loader_fuzzer.cc)
  add_executable(mjcf_model_fuzzer ${CMAKE_SOURCE_DIR}/fuzz/mjcf_model_fuzzer.cc)
  add_executable(cli_fuzzer ${CMAKE_SOURCE_DIR}/fuzz/cli_fuzzer.cc ${XSTIFF_CLI_FUZZ_SOURCES})
  target_link_libraries(cli_fuzzer PRIVATE CLI11::CLI11)
  foreach(fuzzer scenario_loader_fuzzer mjcf_model_fuzzer cli_fuzzer)
    target_link_libraries(${fuzzer} PRIVATE xstiff)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
