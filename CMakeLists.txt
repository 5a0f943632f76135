cmake_minimum_required(VERSION 3.20)
project(hrisim VERSION 0.2.0 LANGUAGES C CXX)
include(GNUInstallDirs)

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
# CI builds with warnings as errors (scripts/build.sh sets it when CI is set).
option(HRISIM_WERROR "treat compiler warnings as errors" OFF)
set(HRISIM_WARNINGS -Wall -Wextra)
if(HRISIM_WERROR)
  list(APPEND HRISIM_WARNINGS -Werror)
endif()

# All dependencies come from Debian 12 (scripts/install-deps.sh installs them).
find_package(mujoco REQUIRED)          # libmujoco-dev 2.2.2 (needs libqhull-dev for its config)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # nlohmann-json3-dev: the external planner protocol (docs/external-planners.md)
find_path(LODEPNG_INCLUDE_DIR lodepng.h REQUIRED)
find_library(LODEPNG_LIBRARY lodepng REQUIRED)

# One static library per layer, each linking only the layers below it (docs/architecture.md):
# common < world < planning < execution, crowd < tasks < agents < sim < results < batch < analysis
# < cli, with render on common and world, and recordings (recorded pedestrians, docs/recordings.md)
# on common alone (agents replay them, analysis scores on them). A layer's folder may hold one
# folder per component family (planning/global_planners/, agents/robot_controllers/, ...); they
# belong to its library. The check_layers target fails the build when a file includes a header
# of a layer it may not use (scripts/check-layers.sh), so the order cannot erode.
set(HRISIM_LAYERS common world render recordings planning execution crowd tasks agents sim results batch analysis)
# Debian's libfmt is built by GCC, which mangles the instantiation fmt::detail::vformat_to<char>
# the headers declare extern by the declared (dependent) type of its buffer_context argument;
# clang mangles it by the resolved type, so a clang build (scripts/fuzz.sh) does not link
# against libfmt.so. Clang builds compile fmt from its headers instead.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(HRISIM_FMT fmt::fmt-header-only)
else()
  set(HRISIM_FMT fmt::fmt)
endif()
set(HRISIM_DEPS_common yaml-cpp ${HRISIM_FMT} Eigen3::Eigen)
set(HRISIM_DEPS_world hrisim_common mujoco::mujoco)
set(HRISIM_DEPS_render hrisim_world PkgConfig::OSMESA ${LODEPNG_LIBRARY})
set(HRISIM_DEPS_recordings hrisim_common)
set(HRISIM_DEPS_planning hrisim_world ${LODEPNG_LIBRARY})
set(HRISIM_DEPS_execution hrisim_planning)
set(HRISIM_DEPS_crowd hrisim_planning)
set(HRISIM_DEPS_tasks hrisim_planning)
set(HRISIM_DEPS_agents hrisim_tasks hrisim_execution hrisim_crowd hrisim_recordings)
set(HRISIM_DEPS_sim hrisim_agents)
set(HRISIM_DEPS_results hrisim_sim)
set(HRISIM_DEPS_batch hrisim_results hrisim_render)
set(HRISIM_DEPS_analysis hrisim_batch)
# The version and git revision (src/common/build_info.h), rewritten on every build when they
# change, so `hrisim --version` and the manifests name the commit the binary was built from.
set(HRISIM_BUILD_INFO ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
set(HRISIM_BUILD_INFO_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
    -DOUT=${HRISIM_BUILD_INFO} -P ${CMAKE_SOURCE_DIR}/scripts/cmake/build-info.cmake)
execute_process(COMMAND ${HRISIM_BUILD_INFO_COMMAND})
add_custom_target(hrisim_build_info COMMAND ${HRISIM_BUILD_INFO_COMMAND} BYPRODUCTS ${HRISIM_BUILD_INFO} VERBATIM)
# A build-tree binary finds models/, scenarios/ and scripts/ through this file (common/data_dir.h);
# an installed one through <prefix>/share/hrisim. No source path is compiled in.
file(WRITE ${CMAKE_BINARY_DIR}/hrisim-source-dir "${CMAKE_SOURCE_DIR}\n")

set(HRISIM_ALL_SOURCES)
foreach(layer ${HRISIM_LAYERS})
  file(GLOB_RECURSE layer_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${layer}/*.cpp)
  file(GLOB_RECURSE layer_headers CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${layer}/*.h)
  list(APPEND HRISIM_ALL_SOURCES ${layer_sources} ${layer_headers})
  if(layer STREQUAL "common")
    list(APPEND layer_sources ${HRISIM_BUILD_INFO})
  endif()
  add_library(hrisim_${layer} STATIC ${layer_sources})
  add_library(hrisim::hrisim_${layer} ALIAS hrisim_${layer})
  set_target_properties(hrisim_${layer} PROPERTIES EXPORT_NAME ${layer} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(hrisim_${layer} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hrisim> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    ${LODEPNG_INCLUDE_DIR})
  target_link_libraries(hrisim_${layer} PUBLIC ${HRISIM_DEPS_${layer}})
  target_compile_options(hrisim_${layer} PRIVATE ${HRISIM_WARNINGS})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/src/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hrisim/${layer}
          FILES_MATCHING PATTERN "*.h")
endforeach()
# The results browser's page (src/view/, docs/results-browser.md) embedded into hrisim_analysis
# as NUL-terminated byte arrays, so `hrisim view` needs no files beside the binary. Written at
# configure time; an edited page file re-runs the configure step.
set(HRISIM_VIEW_ASSETS_CPP ${CMAKE_BINARY_DIR}/generated/results_page_assets.cpp)
set(view_assets_text "// Generated by CMakeLists.txt from src/view/; do not edit.\nnamespace hrisim {\n")
foreach(asset "kResultsPageHtml;index.html" "kResultsPageJs;viewer.js" "kResultsPageCss;viewer.css")
  list(GET asset 0 symbol)
  list(GET asset 1 file)
  set(path ${CMAKE_SOURCE_DIR}/src/view/${file})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  file(READ ${path} hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  string(APPEND view_assets_text "extern const unsigned char ${symbol}[];\nconst unsigned char ${symbol}[] = {${bytes}0};\n")
endforeach()
string(APPEND view_assets_text "}  // namespace hrisim\n")
file(CONFIGURE OUTPUT ${HRISIM_VIEW_ASSETS_CPP} CONTENT "${view_assets_text}" @ONLY)
target_sources(hrisim_analysis PRIVATE ${HRISIM_VIEW_ASSETS_CPP})

# A sanitized build's static libraries need the sanitizer runtimes: the installed package says
# so (INTERFACE_LINK_OPTIONS), so a project linking it (examples/extension/) links them too.
if(HRISIM_SANITIZE)
  target_link_options(hrisim_common INTERFACE -fsanitize=address,undefined)
endif()

# Planners from outside (docs/external-planners.md): the external controller's JSON, and the
# plugin controller's dlopen of libraries built against include/hrisim_planner.h.
target_include_directories(hrisim_agents PRIVATE ${CMAKE_SOURCE_DIR}/include)
# nlohmann-json is header-only and used inside only: not a dependency of the installed package.
target_link_libraries(hrisim_agents PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> ${CMAKE_DL_LIBS})
add_dependencies(hrisim_common hrisim_build_info)

file(GLOB CLI_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp ${CMAKE_SOURCE_DIR}/src/cli/*.h)
file(GLOB HRISIM_PYTHON_LAYER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/*.cpp ${CMAKE_SOURCE_DIR}/src/python/*.h)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/check_layers.stamp
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check-layers.sh ${CMAKE_SOURCE_DIR}/src
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/check_layers.stamp
  DEPENDS ${HRISIM_ALL_SOURCES} ${CLI_FILES} ${HRISIM_PYTHON_LAYER_FILES} ${CMAKE_SOURCE_DIR}/scripts/check-layers.sh
  COMMENT "Checking that no layer includes a higher one")
add_custom_target(check_layers ALL DEPENDS ${CMAKE_BINARY_DIR}/check_layers.stamp)
foreach(layer ${HRISIM_LAYERS})
  add_dependencies(hrisim_${layer} check_layers)
endforeach()

# The command line as a library too (cli/app.h: RunCli), so a program that registers its own
# components has the full `hrisim` command (examples/extension/). CLI11 is header-only and used
# inside only, so consumers of the installed package do not need it.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
add_library(hrisim_cli STATIC ${CLI_SOURCES})
add_library(hrisim::hrisim_cli ALIAS hrisim_cli)
set_target_properties(hrisim_cli PROPERTIES EXPORT_NAME cli POSITION_INDEPENDENT_CODE ON)
target_link_libraries(hrisim_cli PUBLIC hrisim_analysis hrisim_render hrisim_recordings PRIVATE $<BUILD_INTERFACE:CLI11::CLI11>)
target_compile_options(hrisim_cli PRIVATE ${HRISIM_WARNINGS})
install(FILES ${CMAKE_SOURCE_DIR}/src/cli/app.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hrisim/cli)

# Everything a program linking hrisim needs (the CLI, the tests, a user's own main); installed
# as hrisim::hrisim.
add_library(hrisim_core INTERFACE)
add_library(hrisim::hrisim ALIAS hrisim_core)
set_target_properties(hrisim_core PROPERTIES EXPORT_NAME hrisim)
target_link_libraries(hrisim_core INTERFACE hrisim_cli hrisim_analysis hrisim_render)

add_executable(hrisim ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
target_link_libraries(hrisim PRIVATE hrisim_core)
target_compile_options(hrisim PRIVATE ${HRISIM_WARNINGS})

# The example planner plugin (examples/planners/, docs/external-planners.md): plain C against
# include/hrisim_planner.h alone; the tests and scenarios/compare-your-planner.yaml load it.
add_library(straight_to_goal_planner MODULE ${CMAKE_SOURCE_DIR}/examples/planners/straight_to_goal.c)
target_include_directories(straight_to_goal_planner PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(straight_to_goal_planner PRIVATE m)
target_compile_options(straight_to_goal_planner PRIVATE ${HRISIM_WARNINGS} -std=c99 -fvisibility=hidden)
set_target_properties(straight_to_goal_planner PROPERTIES OUTPUT_NAME straight_to_goal PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples/planners)

# A plugin that misbehaves on purpose (exit(), _exit(), absurd paths) for tests/test_hostile.cpp.
add_library(hostile_plugin MODULE ${CMAKE_SOURCE_DIR}/tests/planners/hostile_plugin.c)
target_include_directories(hostile_plugin PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_compile_options(hostile_plugin PRIVATE ${HRISIM_WARNINGS} -std=gnu99 -fvisibility=hidden)
set_target_properties(hostile_plugin PROPERTIES PREFIX lib LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/planners)

# One plugin source built for ABI versions 1 (loaded: the version before the intent fields) and
# 3 (refused) for tests/test_external_planner.cpp.
foreach(abi 1 3)
  add_library(abi${abi}_plugin MODULE ${CMAKE_SOURCE_DIR}/tests/planners/abi_version_plugin.c)
  target_include_directories(abi${abi}_plugin PRIVATE ${CMAKE_SOURCE_DIR}/include)
  target_compile_definitions(abi${abi}_plugin PRIVATE PLUGIN_ABI=${abi})
  target_compile_options(abi${abi}_plugin PRIVATE ${HRISIM_WARNINGS} -std=c99 -fvisibility=hidden)
  set_target_properties(abi${abi}_plugin PROPERTIES PREFIX lib LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/planners)
endforeach()

enable_testing()
find_package(GTest REQUIRED)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/plugins/*.cpp)
add_executable(hrisim_tests ${TEST_SOURCES})
target_link_libraries(hrisim_tests PRIVATE hrisim_core GTest::gtest)  # tests/main.cpp registers the components
# The tests and their plugins (tests/plugins/) compile into this one target, with the library's flags.
target_compile_options(hrisim_tests PRIVATE ${HRISIM_WARNINGS})
# The checkout's, the binary's and the plugins' paths in one generated file (tests/test_paths.h),
# so no other test object names this checkout or build and ccache shares them between checkouts.
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/test_paths.cpp CONTENT "#include \"test_paths.h\"
namespace hrisim::test::paths {
const char* const kSourceDir = \"${CMAKE_SOURCE_DIR}\";
const char* const kBinary = \"$<TARGET_FILE:hrisim>\";
const char* const kExamplePlugin = \"$<TARGET_FILE:straight_to_goal_planner>\";
const char* const kAbi1Plugin = \"$<TARGET_FILE:abi1_plugin>\";
const char* const kAbi3Plugin = \"$<TARGET_FILE:abi3_plugin>\";
const char* const kHostilePlugin = \"$<TARGET_FILE:hostile_plugin>\";
}  // namespace hrisim::test::paths
")
target_sources(hrisim_tests PRIVATE ${CMAKE_BINARY_DIR}/test_paths.cpp)
target_include_directories(hrisim_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(hrisim_tests hrisim straight_to_goal_planner hostile_plugin abi1_plugin abi3_plugin)
include(GoogleTest)
gtest_discover_tests(hrisim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The layer check accepts the tree and refuses a lower layer including a higher one.
add_test(NAME check_layers COMMAND bash ${CMAKE_SOURCE_DIR}/tests/test_check_layers.sh)

# A private single-node Slurm runs a 4-shard job array and its merge (skipped, exit 77, when
# Slurm is not installed and CI is not set).
add_test(NAME slurm_job_array COMMAND bash ${CMAKE_SOURCE_DIR}/tests/test_slurm.sh $<TARGET_FILE:hrisim>)
set_tests_properties(slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)

# The results browser in a real browser: Debian's chromium, headless, driven by puppeteer-core
# (npm, pinned in tests/browser/package-lock.json), which the set-up fetches into
# build/browser-test/ (scripts/fetch-browser-deps.sh: scripts/build.sh runs it, and the target
# browser_test_deps); the test never goes to the network. Skipped (exit 77) without chromium,
# node or the fetched packages unless CI is set.
add_custom_target(browser_test_deps COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fetch-browser-deps.sh ${CMAKE_BINARY_DIR}
  COMMENT "npm ci: the results browser test's puppeteer-core into ${CMAKE_BINARY_DIR}/browser-test" VERBATIM)
add_test(NAME results_browser COMMAND bash ${CMAKE_SOURCE_DIR}/tests/browser/test_results_browser.sh
  $<TARGET_FILE:hrisim> ${CMAKE_BINARY_DIR})
set_tests_properties(results_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The libFuzzer target compiled with clang against this build's libraries and run for a few
# seconds, so scripts/fuzz.sh cannot break unnoticed (skipped, exit 77, without clang++).
add_test(NAME fuzz_parsers_smoke COMMAND bash ${CMAKE_SOURCE_DIR}/tests/test_fuzz_smoke.sh ${CMAKE_SOURCE_DIR}
  ${CMAKE_BINARY_DIR})
set_tests_properties(fuzz_parsers_smoke PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

if(HRISIM_FUZZ)
  add_executable(fuzz_parsers ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_parsers.cpp)
  target_include_directories(fuzz_parsers PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(fuzz_parsers PRIVATE hrisim_core)
  target_compile_definitions(fuzz_parsers PRIVATE HRISIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_options(fuzz_parsers PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_parsers PRIVATE ${HRISIM_WARNINGS})
endif()

find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/bench/*.cpp)
add_executable(hrisim_bench ${BENCH_SOURCES})
target_link_libraries(hrisim_bench PRIVATE hrisim_core benchmark::benchmark)
target_compile_options(hrisim_bench PRIVATE ${HRISIM_WARNINGS})
add_dependencies(hrisim_bench straight_to_goal_planner)
target_sources(hrisim_bench PRIVATE ${CMAKE_BINARY_DIR}/test_paths.cpp)  # tests/test_paths.h
target_include_directories(hrisim_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)

# The Python module (src/python/, docs/python.md): `hrisim` with the C++ core `hrisim._core`,
# built wherever pybind11 is found (Debian: pybind11-dev). Importable from the build tree with
# PYTHONPATH=build/python; installed into lib/python3/dist-packages/hrisim (the .deb's /usr).
# Debian's interpreter, whose numpy and pytest install-deps installs (not a pyenv or venv one
# earlier on PATH); -DPython_EXECUTABLE=... chooses another.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(pybind11_FOUND)
  set(HRISIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/hrisim)
  file(GLOB HRISIM_PYTHON_CPP CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/*.cpp ${CMAKE_SOURCE_DIR}/src/python/*.h)
  file(GLOB HRISIM_PYTHON_PY CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/hrisim/*.py)
  pybind11_add_module(hrisim_python MODULE ${HRISIM_PYTHON_CPP})
  target_link_libraries(hrisim_python PRIVATE hrisim_batch hrisim_render)
  target_compile_options(hrisim_python PRIVATE ${HRISIM_WARNINGS})
  set_target_properties(hrisim_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${HRISIM_PYTHON_DIR})
  add_dependencies(hrisim_python check_layers)
  set(HRISIM_PYTHON_COPIES)
  foreach(py ${HRISIM_PYTHON_PY})
    get_filename_component(name ${py} NAME)
    add_custom_command(OUTPUT ${HRISIM_PYTHON_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${py} ${HRISIM_PYTHON_DIR}/${name}
                       DEPENDS ${py} VERBATIM)
    list(APPEND HRISIM_PYTHON_COPIES ${HRISIM_PYTHON_DIR}/${name})
  endforeach()
  add_custom_target(hrisim_python_sources ALL DEPENDS ${HRISIM_PYTHON_COPIES})
  add_dependencies(hrisim_python hrisim_python_sources)
  # The build-tree package finds models/ and scenarios/ through this file (hrisim/__init__.py),
  # as the build-tree binary does through build/hrisim-source-dir.
  file(WRITE ${HRISIM_PYTHON_DIR}/hrisim-source-dir "${CMAKE_SOURCE_DIR}\n")
  set(HRISIM_PYTHON_DEST lib/python3/dist-packages/hrisim)
  install(TARGETS hrisim_python LIBRARY DESTINATION ${HRISIM_PYTHON_DEST})
  install(FILES ${HRISIM_PYTHON_PY} DESTINATION ${HRISIM_PYTHON_DEST})
  # The pytest suite (tests/python/), against the build tree's package and binary.
  add_test(NAME python COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
           ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python PROPERTIES TIMEOUT 300)
else()
  message(STATUS "pybind11 not found: no Python module (install pybind11-dev, scripts/install-deps.sh)")
endif()

# The plot scripts' own tests (tests/plots/: compare_planners.py, the bootstrap intervals), with
# Debian's interpreter and its numpy, matplotlib and pytest (scripts/install-deps.sh).
if(Python_EXECUTABLE)
  add_test(NAME plots_python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/plots)
  set_tests_properties(plots_python PROPERTIES TIMEOUT 300)
endif()

include(scripts/cmake/install.cmake)

# The install tree and the extension built against it (examples/extension/), and the .deb. The
# extension is built with -Werror when this build is (HRISIM_WERROR, passed on by the script).
add_test(NAME install_and_extension COMMAND bash ${CMAKE_SOURCE_DIR}/tests/test_install.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
  $<IF:$<BOOL:${HRISIM_WERROR}>,ON,OFF>)
set_tests_properties(install_and_extension PROPERTIES TIMEOUT 600)
add_test(NAME debian_package COMMAND bash ${CMAKE_SOURCE_DIR}/tests/test_package.sh ${CMAKE_BINARY_DIR})
set_tests_properties(debian_package PROPERTIES TIMEOUT 300)
