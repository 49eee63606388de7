# The table generator: an offline tool on GMP, never installed.
find_library(SUBMOMENTS_GMP_LIBRARY gmp REQUIRED)
find_library(SUBMOMENTS_GMPXX_LIBRARY gmpxx REQUIRED)
find_path(SUBMOMENTS_GMPXX_INCLUDE gmpxx.h REQUIRED)

add_executable(submoments-generate main.cpp schemes.cpp forms.cpp emit.cpp)
target_compile_features(submoments-generate PRIVATE cxx_std_17)
target_include_directories(submoments-generate PRIVATE ${SUBMOMENTS_GMPXX_INCLUDE})
target_link_libraries(submoments-generate PRIVATE ${SUBMOMENTS_GMPXX_LIBRARY} ${SUBMOMENTS_GMP_LIBRARY})
# The solver's inner loops dominate the regeneration time: optimise even in debug builds.
target_compile_options(submoments-generate PRIVATE -O2)

# Rewrites the checked-in tables.
add_custom_target(submoments-regenerate
  COMMAND submoments-generate --out ${PROJECT_SOURCE_DIR}/include/submoments/tables
  COMMENT "Regenerating include/submoments/tables"
  VERBATIM)
