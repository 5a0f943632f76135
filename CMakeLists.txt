cmake_minimum_required(VERSION 3.20)
project(hrisim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Opt-in checks (docs/architecture.md "Sanitizers and fuzzing"): scripts/sanitize.sh builds with
# HRISIM_SANITIZE into build-asan/, scripts/fuzz.sh with clang and HRISIM_FUZZ into build-fuzz/.
option(HRISIM_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer on every target" OFF)
option(HRISIM_FUZZ "the libFuzzer target fuzz_parsers (clang only)" OFF)
if(HRISIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HRISIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# All dependencies come from Debian 12 (scripts/install-deps.sh installs them).
find_package(mujoco REQUIRED)          # libmujoco-dev 2.2.2 (needs libqhull-dev for its config)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(CLI11 CONFIG REQUIRED)
find_path(LODEPNG_INCLUDE_DIR lodepng.h REQUIRED)
find_library(LODEPNG_LIBRARY lodepng REQUIRED)

# One static library per layer, each linking only the layers below it (docs/architecture.md):
# common < world < nav < tasks < agents < sim < results < batch < analysis < cli, with render on
# common and world. The check_layers target fails the build when a file includes a header of a
# layer it may not use (scripts/check-layers.sh), so the order cannot erode.
set(HRISIM_LAYERS common world render nav tasks agents sim results batch analysis)
set(HRISIM_DEPS_common yaml-cpp fmt::fmt Eigen3::Eigen)
set(HRISIM_DEPS_world hrisim_common mujoco::mujoco)
set(HRISIM_DEPS_render hrisim_world PkgConfig::OSMESA ${LODEPNG_LIBRARY})
set(HRISIM_DEPS_nav hrisim_world ${LODEPNG_LIBRARY})
set(HRISIM_DEPS_tasks hrisim_nav)
set(HRISIM_DEPS_agents hrisim_tasks)
set(HRISIM_DEPS_sim hrisim_agents)
set(HRISIM_DEPS_results hrisim_sim)
set(HRISIM_DEPS_batch hrisim_results hrisim_render)
set(HRISIM_DEPS_analysis hrisim_batch)
set(HRISIM_ALL_SOURCES)
foreach(layer ${HRISIM_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${layer}/*.cpp)
  file(GLOB layer_headers CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${layer}/*.h)
  list(APPEND HRISIM_ALL_SOURCES ${layer_sources} ${layer_headers})
  add_library(hrisim_${layer} STATIC ${layer_sources})
  target_include_directories(hrisim_${layer} PUBLIC ${CMAKE_SOURCE_DIR}/src ${LODEPNG_INCLUDE_DIR})
  target_link_libraries(hrisim_${layer} PUBLIC ${HRISIM_DEPS_${layer}})
  target_compile_options(hrisim_${layer} PRIVATE -Wall -Wextra)
  target_compile_definitions(hrisim_${layer} PUBLIC
    HRISIM_VERSION="${PROJECT_VERSION}"
    HRISIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
# Everything a program linking hrisim needs (the CLI, the tests, a user's own main).
add_library(hrisim_core INTERFACE)
target_link_libraries(hrisim_core INTERFACE hrisim_analysis hrisim_render)

file(GLOB CLI_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp ${CMAKE_SOURCE_DIR}/src/cli/*.h)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/check_layers.stamp
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check-layers.sh ${CMAKE_SOURCE_DIR}/src
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/check_layers.stamp
  DEPENDS ${HRISIM_ALL_SOURCES} ${CLI_FILES} ${CMAKE_SOURCE_DIR}/scripts/check-layers.sh
  COMMENT "Checking that no layer includes a higher one")
add_custom_target(check_layers ALL DEPENDS ${CMAKE_BINARY_DIR}/check_layers.stamp)
foreach(layer ${HRISIM_LAYERS})
  add_dependencies(hrisim_${layer} check_layers)
endforeach()

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(hrisim ${CLI_SOURCES})
target_link_libraries(hrisim PRIVATE hrisim_core)
target_link_libraries(hrisim PRIVATE CLI11::CLI11)
target_compile_options(hrisim PRIVATE -Wall -Wextra)

enable_testing()
find_package(GTest REQUIRED)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/plugins/*.cpp)
add_executable(hrisim_tests ${TEST_SOURCES})
target_link_libraries(hrisim_tests PRIVATE hrisim_core GTest::gtest GTest::gtest_main)
target_compile_definitions(hrisim_tests PRIVATE HRISIM_BINARY="$<TARGET_FILE:hrisim>")
add_dependencies(hrisim_tests hrisim)
include(GoogleTest)
gtest_discover_tests(hrisim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The layer check accepts the tree and refuses a lower layer including a higher one.
add_test(NAME check_layers COMMAND bash ${CMAKE_SOURCE_DIR}/tests/test_check_layers.sh)

# A private single-node Slurm runs a 4-shard job array and its merge (skipped, exit 77, when
# Slurm is not installed and CI is not set).
add_test(NAME slurm_job_array COMMAND bash ${CMAKE_SOURCE_DIR}/tests/test_slurm.sh $<TARGET_FILE:hrisim>)
set_tests_properties(slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)

if(HRISIM_FUZZ)
  add_executable(fuzz_parsers ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_parsers.cpp)
  target_include_directories(fuzz_parsers PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(fuzz_parsers PRIVATE hrisim_core)
  target_link_options(fuzz_parsers PRIVATE -fsanitize=fuzzer)
endif()

find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/bench/*.cpp)
add_executable(hrisim_bench ${BENCH_SOURCES})
target_link_libraries(hrisim_bench PRIVATE hrisim_core benchmark::benchmark)
