# `cmake --install build --prefix P` and the .deb (cpack): the hrisim command, the layer
# libraries and their headers, the data (models/, scenarios/, the plot scripts, the baselines)
# and a CMake package, so `find_package(hrisim)` gives hrisim::hrisim (docs/install.md).
#
#   P/bin/hrisim
#   P/lib/libhrisim_<layer>.a, P/include/hrisim/<layer>/*.h
#   P/lib/cmake/hrisim/hrisimConfig.cmake (+ ConfigVersion, Targets)
#   P/share/hrisim/{models,scenarios,scripts/plots,baselines}   found by common/data_dir.h
#   P/share/hrisim/examples/planners/, P/lib/hrisim/planners/libstraight_to_goal.so
#   P/share/doc/hrisim/{README.md,CHANGELOG.md,docs/}
include(CMakePackageConfigHelpers)

install(TARGETS hrisim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(HRISIM_EXPORTED_LIBRARIES)
foreach(layer ${HRISIM_LAYERS} cli)
  list(APPEND HRISIM_EXPORTED_LIBRARIES hrisim_${layer})
endforeach()
install(TARGETS ${HRISIM_EXPORTED_LIBRARIES} hrisim_core EXPORT hrisimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hrisim)
if(EXISTS ${CMAKE_SOURCE_DIR}/include)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
endif()

set(HRISIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hrisim)
install(EXPORT hrisimTargets NAMESPACE hrisim:: DESTINATION ${HRISIM_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/scripts/cmake/hrisimConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/hrisimConfig.cmake
                              INSTALL_DESTINATION ${HRISIM_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/hrisimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/hrisimConfig.cmake ${CMAKE_BINARY_DIR}/hrisimConfigVersion.cmake
        DESTINATION ${HRISIM_CMAKE_DIR})

set(HRISIM_DATA_DEST ${CMAKE_INSTALL_DATADIR}/hrisim)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/models ${CMAKE_SOURCE_DIR}/scenarios ${CMAKE_SOURCE_DIR}/baselines
        DESTINATION ${HRISIM_DATA_DEST})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scripts/plots DESTINATION ${HRISIM_DATA_DEST}/scripts
        PATTERN "__pycache__" EXCLUDE)
# The example planners (docs/external-planners.md, README "Compare your planner"): the Python
# one and the C plugin's source as data, the built plugin beside the libraries (it is
# architecture-dependent). The installed compare-your-planner.yaml names the plugin's installed
# place; the tree's names the build tree's (build/examples/planners/).
install(FILES ${CMAKE_SOURCE_DIR}/examples/planners/straight_to_goal.py ${CMAKE_SOURCE_DIR}/examples/planners/straight_to_goal.c
        DESTINATION ${HRISIM_DATA_DEST}/examples/planners)
set(HRISIM_PLUGIN_DEST ${CMAKE_INSTALL_LIBDIR}/hrisim/planners)
install(TARGETS straight_to_goal_planner LIBRARY DESTINATION ${HRISIM_PLUGIN_DEST})
file(RELATIVE_PATH HRISIM_PLUGIN_FROM_SCENARIOS /prefix/${HRISIM_DATA_DEST}/scenarios /prefix/${HRISIM_PLUGIN_DEST})
set(HRISIM_COMPARE_SCENARIO ${CMAKE_SOURCE_DIR}/scenarios/compare-your-planner.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HRISIM_COMPARE_SCENARIO})
file(READ ${HRISIM_COMPARE_SCENARIO} HRISIM_COMPARE_TEXT)
set(HRISIM_TREE_PLUGIN "library: ../build/examples/planners/libstraight_to_goal.so")
string(FIND "${HRISIM_COMPARE_TEXT}" "${HRISIM_TREE_PLUGIN}" HRISIM_AT)
if(HRISIM_AT LESS 0)
  message(FATAL_ERROR "${HRISIM_COMPARE_SCENARIO} no longer says '${HRISIM_TREE_PLUGIN}': update scripts/cmake/install.cmake")
endif()
string(REPLACE "${HRISIM_TREE_PLUGIN}" "library: ${HRISIM_PLUGIN_FROM_SCENARIOS}/libstraight_to_goal.so"
       HRISIM_COMPARE_TEXT "${HRISIM_COMPARE_TEXT}")
file(WRITE ${CMAKE_BINARY_DIR}/installed/compare-your-planner.yaml "${HRISIM_COMPARE_TEXT}")
install(FILES ${CMAKE_BINARY_DIR}/installed/compare-your-planner.yaml DESTINATION ${HRISIM_DATA_DEST}/scenarios)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/CHANGELOG.md ${CMAKE_SOURCE_DIR}/CONTRIBUTING.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The Debian package: hrisim_<version>_amd64.deb in build/ (`cpack --config build/CPackConfig.cmake`,
# or scripts/package.sh). Its dependencies are the Debian runtime packages: the shared
# libraries found by dpkg-shlibdeps, plus what the plot scripts and building against the
# installed package need.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hrisim)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "hrisim developers <hrisim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "batch experiments for human-aware robot planning on MuJoCo")
set(CPACK_PACKAGE_DESCRIPTION "Reproduces the experiments of T. Kruse, Planning for Human Robot Interaction (2014), and runs scenario sweeps of human-aware robot planners.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-matplotlib, python3-numpy, python3-yaml")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libmujoco-dev, libeigen3-dev, libyaml-cpp-dev, libfmt-dev, libosmesa6-dev, liblodepng-dev, libqhull-dev, cmake, g++, slurm-wlm")
set(CPACK_STRIP_FILES bin/hrisim)
include(CPack)
