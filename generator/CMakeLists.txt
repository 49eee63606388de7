# SPDX-License-Identifier: MIT
# The table generator: a thin front end over the library's exact solver (solver/*.hpp), on GMP.
# Installed with the package as its component "generator" (the imported target
# submoments::generate), for submoments_add_scheme.
add_executable(submoments-generate main.cpp schemes.cpp emit.cpp surfaces.cpp surface_forms.cpp surface_moment_forms.cpp)
add_executable(submoments::generate ALIAS submoments-generate)
set_target_properties(submoments-generate PROPERTIES EXPORT_NAME generate)
target_compile_features(submoments-generate PRIVATE cxx_std_17)
target_link_libraries(submoments-generate PRIVATE submoments::rational)
# The solver's inner loops dominate the regeneration time: optimise even in debug builds.
target_compile_options(submoments-generate PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-O2>)

if(SUBMOMENTS_INSTALL)
  # The program and its imported target (find_package(... COMPONENTS generator)) together.
  install(TARGETS submoments-generate EXPORT submoments-generator-targets
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT generator)
  install(EXPORT submoments-generator-targets NAMESPACE submoments::
    DESTINATION ${SUBMOMENTS_INSTALL_CMAKEDIR} COMPONENT generator)
endif()

if(SUBMOMENTS_DEVELOPER)
  # Rewrites the checked-in tables (and the tests' tensors).
  add_custom_target(submoments-regenerate
    COMMAND submoments-generate --out ${PROJECT_SOURCE_DIR}/include/submoments/tables
            --tensors ${PROJECT_SOURCE_DIR}/tests/tables/data
    COMMENT "Regenerating include/submoments/tables and tests/tables/data"
    VERBATIM)
  add_custom_target(submoments-regenerate-surfaces
    COMMAND submoments-generate --surfaces ${PROJECT_SOURCE_DIR}/include/submoments/tables/surfaces
    COMMENT "Regenerating include/submoments/tables/surfaces"
    VERBATIM)
endif()
