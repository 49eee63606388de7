# SPDX-License-Identifier: MIT
# Installation and the CMake package:
#   find_package(submoments CONFIG REQUIRED [COMPONENTS rational eigen generator compiled])
# gives submoments::submoments (headers, standard library only), the function
# submoments_add_scheme and, when asked for, submoments::rational (adds GMP's gmpxx and gmp),
# submoments::eigen (adds Eigen3::Eigen), submoments::generate (the generator, installed
# when it was built; generator/CMakeLists.txt installs it) and submoments::compiled (the
# kernels compiled once, a static library).
include(CMakePackageConfigHelpers)

# The optional targets in the build tree too (tests, command line tool), where their
# dependency is present; CMakeLists.txt has looked for GMP (submoments-gmp.cmake).
if(SUBMOMENTS_GMP_FOUND)
  add_library(submoments_rational INTERFACE)
  add_library(submoments::rational ALIAS submoments_rational)
  target_include_directories(submoments_rational INTERFACE ${SUBMOMENTS_GMP_INCLUDE_DIRS})
  target_link_libraries(submoments_rational INTERFACE submoments ${SUBMOMENTS_GMP_LIBRARIES})
endif()
find_package(Eigen3 3.3 CONFIG QUIET)
if(TARGET Eigen3::Eigen)
  add_library(submoments_eigen INTERFACE)
  add_library(submoments::eigen ALIAS submoments_eigen)
  target_link_libraries(submoments_eigen INTERFACE submoments Eigen3::Eigen)
endif()

# The install rules: only when asked for (SUBMOMENTS_INSTALL, on when submoments is the top-level
# project), so that a project taking the sources with add_subdirectory or FetchContent installs
# nothing of them. Each rule belongs to a component, so that
#   cmake --install <build> --component development|generator|command
# installs one part: "development" the headers, the compiled library, the CMake package and
# the pkg-config files; "generator" submoments-generate (generator/CMakeLists.txt) and
# "command" submoments (cli/CMakeLists.txt).
if(NOT SUBMOMENTS_INSTALL)
  return()
endif()

set(SUBMOMENTS_INSTALL_CMAKEDIR ${CMAKE_INSTALL_DATADIR}/cmake/submoments
  CACHE STRING "Where the submoments package configuration is installed")

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
install(TARGETS submoments EXPORT submoments-targets)
install(EXPORT submoments-targets NAMESPACE submoments:: DESTINATION ${SUBMOMENTS_INSTALL_CMAKEDIR}
  COMPONENT development)
if(TARGET submoments_compiled)
  # Its own export set: only COMPONENTS compiled brings a library built for this machine.
  install(TARGETS submoments_compiled EXPORT submoments-compiled-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  install(EXPORT submoments-compiled-targets NAMESPACE submoments:: DESTINATION ${SUBMOMENTS_INSTALL_CMAKEDIR}
    COMPONENT development)
endif()

configure_package_config_file(cmake/submoments-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/submoments-config.cmake
  INSTALL_DESTINATION ${SUBMOMENTS_INSTALL_CMAKEDIR})
# Headers and a generator that only runs on the build machine serve every target architecture;
# the compiled kernels only their own.
if(TARGET submoments_compiled)
  set(_submoments_arch)
else()
  set(_submoments_arch ARCH_INDEPENDENT)
endif()
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/submoments-config-version.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ${_submoments_arch})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/submoments COMPONENT development)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/submoments-config.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/submoments-config-version.cmake
  ${CMAKE_CURRENT_LIST_DIR}/submoments-add-scheme.cmake
  ${CMAKE_CURRENT_LIST_DIR}/submoments-gmp.cmake
  DESTINATION ${SUBMOMENTS_INSTALL_CMAKEDIR} COMPONENT development)

# pkg-config: submoments (the headers), submoments-rational (adds GMP's gmpxx.pc) and, with the
# compiled kernels, submoments-compiled (the static library). The headers' files go to the
# architecture-independent share/pkgconfig, the library's beside it in lib/pkgconfig. Their
# prefix is found from where the file is (${pcfiledir}), so that a tree installed with
# cmake --install --prefix elsewhere than it was configured for, or a package unpacked
# anywhere, still points at its own headers and library.
function(_submoments_pkgconfig name pcdir)
  # Relative install directories are written relative to the prefix, absolute ones as they are.
  if(IS_ABSOLUTE "${pcdir}")
    set(SUBMOMENTS_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  else()
    file(RELATIVE_PATH _up "/${pcdir}" "/")
    string(REGEX REPLACE "/$" "" _up "${_up}")
    set(SUBMOMENTS_PC_PREFIX "\${pcfiledir}/${_up}")
  endif()
  foreach(_dir INCLUDEDIR LIBDIR)
    if(IS_ABSOLUTE "${CMAKE_INSTALL_${_dir}}")
      set(SUBMOMENTS_PC_${_dir} "${CMAKE_INSTALL_${_dir}}")
    else()
      set(SUBMOMENTS_PC_${_dir} "\${prefix}/${CMAKE_INSTALL_${_dir}}")
    endif()
  endforeach()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/pkgconfig/${name}.pc.in
    ${PROJECT_BINARY_DIR}/pkgconfig/${name}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${name}.pc DESTINATION ${pcdir} COMPONENT development)
endfunction()
_submoments_pkgconfig(submoments ${CMAKE_INSTALL_DATADIR}/pkgconfig)
_submoments_pkgconfig(submoments-rational ${CMAKE_INSTALL_DATADIR}/pkgconfig)
if(TARGET submoments_compiled)
  _submoments_pkgconfig(submoments-compiled ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
