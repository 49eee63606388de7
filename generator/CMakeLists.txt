# The table generator: a thin front end over the library's exact solver (solver/*.hpp), on GMP.
find_library(SUBMOMENTS_GMP_LIBRARY gmp REQUIRED)
find_library(SUBMOMENTS_GMPXX_LIBRARY gmpxx REQUIRED)
find_path(SUBMOMENTS_GMPXX_INCLUDE gmpxx.h REQUIRED)

add_executable(submoments-generate main.cpp schemes.cpp emit.cpp)
add_executable(submoments::generate ALIAS submoments-generate)
target_compile_features(submoments-generate PRIVATE cxx_std_17)
target_include_directories(submoments-generate PRIVATE ${SUBMOMENTS_GMPXX_INCLUDE})
target_link_libraries(submoments-generate PRIVATE submoments ${SUBMOMENTS_GMPXX_LIBRARY} ${SUBMOMENTS_GMP_LIBRARY})
# The solver's inner loops dominate the regeneration time: optimise even in debug builds.
target_compile_options(submoments-generate PRIVATE -O2)

# Rewrites the checked-in tables (and the tests' tensors).
add_custom_target(submoments-regenerate
  COMMAND submoments-generate --out ${PROJECT_SOURCE_DIR}/include/submoments/tables
          --tensors ${PROJECT_SOURCE_DIR}/tests/tables/data
  COMMENT "Regenerating include/submoments/tables and tests/tables/data"
  VERBATIM)
