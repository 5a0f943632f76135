# A lab's own hrisim, built outside hrisim's tree against an installed hrisim
# (cmake --install, or the .deb): one cost model and one robot controller of its own, and the
# whole hrisim command line with them registered (docs/install.md#extension).
#
#   cmake -S examples/extension -B ext-build -DCMAKE_PREFIX_PATH=/path/to/prefix
#   cmake --build ext-build
#   ext-build/my-hrisim run scenario.yaml --out results/ext
cmake_minimum_required(VERSION 3.20)
project(hrisim_extension LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(hrisim 0.2 REQUIRED)

add_executable(my-hrisim main.cpp keep_right.cpp cautious.cpp)
target_link_libraries(my-hrisim PRIVATE hrisim::hrisim)
# The same warnings as hrisim's own targets; tests/test_install.sh passes -DHRISIM_WERROR=ON when
# hrisim's build treats warnings as errors (CI).
option(HRISIM_WERROR "treat compiler warnings as errors" OFF)
target_compile_options(my-hrisim PRIVATE -Wall -Wextra $<$<BOOL:${HRISIM_WERROR}>:-Werror>)
# Where the installed models/ and scenarios/ are, for a binary that is not <prefix>/bin/hrisim.
target_compile_definitions(my-hrisim PRIVATE HRISIM_INSTALLED_DATA_DIR="${hrisim_DATA_DIR}")
