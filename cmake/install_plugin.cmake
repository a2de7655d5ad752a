# `cmake --install build --prefix P`: the stiffness plugin for other MuJoCo programs
# (docs/stiffness.md, "Use the plugin in your own program"). It is the layers xstiff's own CLI
# links, installed as they are: xstiff_stiffness and the layers below it (common, model,
# dynamics), which depend on MuJoCo, Eigen and the C++ runtime only. Installed:
#   P/include/xstiff/stiffness.h, stiffness_c.h       the public headers
#   P/include/xstiff/<layer>/*.h                       the headers they and a C++ spec need
#   P/lib/libxstiff_<layer>.a
#   P/lib/cmake/xstiff/                                find_package(xstiff CONFIG) -> xstiff::stiffness
#   P/lib/pkgconfig/xstiff-stiffness.pc
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

set(XSTIFF_PLUGIN_LAYERS common model dynamics stiffness)
set(XSTIFF_MUJOCO_VERSION ${mujoco_VERSION})  # the MuJoCo the plugin is built against, e.g. 2.2.2

add_library(xstiff::stiffness ALIAS xstiff_stiffness)
target_include_directories(xstiff_stiffness PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
foreach(layer ${XSTIFF_PLUGIN_LAYERS})
  set_target_properties(xstiff_${layer} PROPERTIES EXPORT_NAME ${layer})
  # the layers include each other as "layer/file.h"
  target_include_directories(xstiff_${layer} PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/xstiff>)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/lib/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/xstiff/${layer}
          FILES_MATCHING PATTERN "*.h")
  list(APPEND XSTIFF_PLUGIN_TARGETS xstiff_${layer})
endforeach()
install(FILES ${CMAKE_SOURCE_DIR}/include/xstiff/stiffness.h ${CMAKE_SOURCE_DIR}/include/xstiff/stiffness_c.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/xstiff)
install(TARGETS ${XSTIFF_PLUGIN_TARGETS} EXPORT xstiffTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

set(XSTIFF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/xstiff)
install(EXPORT xstiffTargets NAMESPACE xstiff:: DESTINATION ${XSTIFF_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/xstiffConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/plugin/xstiffConfig.cmake INSTALL_DESTINATION ${XSTIFF_CMAKE_DIR})
# 0.x: only the same minor version is compatible
write_basic_package_version_file(${CMAKE_BINARY_DIR}/plugin/xstiffConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/plugin/xstiffConfig.cmake ${CMAKE_BINARY_DIR}/plugin/xstiffConfigVersion.cmake
        DESTINATION ${XSTIFF_CMAKE_DIR})

# Debian's MuJoCo ships no mujoco.pc: the .pc names -lmujoco itself. Relocatable: the prefix is
# found from the .pc file's own folder.
file(RELATIVE_PATH XSTIFF_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${CMAKE_SOURCE_DIR}/cmake/xstiff-stiffness.pc.in ${CMAKE_BINARY_DIR}/plugin/xstiff-stiffness.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/plugin/xstiff-stiffness.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
