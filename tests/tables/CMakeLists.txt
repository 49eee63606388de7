# SPDX-License-Identifier: MIT
# Tests of the generated tables: exact arithmetic on the data alone, with GMP.
if(NOT TARGET submoments::rational)
  message(FATAL_ERROR "the table tests need GMP with C++ support (Debian: libgmp-dev)")
endif()

add_executable(submoments-table-tests
  table_access.cpp paper_tensors.cpp table_invariance.cpp global_form.cpp)
target_link_libraries(submoments-table-tests PRIVATE
  submoments::rational submoments_test_main)
submoments_strict_warnings(submoments-table-tests)
# Exact arithmetic on big tensors: keep it optimised in every build type.
target_compile_options(submoments-table-tests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-O2>)
catch_discover_tests(submoments-table-tests TEST_PREFIX "tables: ")

if(TARGET submoments-generate)
  # The checked-in tables are exactly what the generator writes now.
  add_test(NAME tables.regenerated_equal_checked_in
    COMMAND ${CMAKE_COMMAND}
      -DGENERATOR=$<TARGET_FILE:submoments-generate>
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/regenerated
      -DCHECKED_IN=${PROJECT_SOURCE_DIR}/include/submoments/tables
      -DCHECKED_IN_TENSORS=${PROJECT_SOURCE_DIR}/tests/tables/data
      -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_regenerated.cmake)
  # About three minutes alone (the six-point scheme's degree 3 takes nearly all of it), seven
  # next to the other tests on two cores: budgeted at twenty; sanitizers slow the solver down.
  # The largest cost: ctest starts it first.
  if(SUBMOMENTS_SANITIZE)
    set(_regeneration_budget 1800)
  else()
    set(_regeneration_budget 1200)
  endif()
  set_tests_properties(tables.regenerated_equal_checked_in PROPERTIES
    LABELS slow TIMEOUT ${_regeneration_budget} COST 1000)

  # Masks that are not binary schemes the solver handles: a clear error, no table.
  function(submoments_rejects name mask message)
    add_test(NAME generator.rejects_${name}
      COMMAND ${CMAKE_COMMAND}
        -DGENERATOR=$<TARGET_FILE:submoments-generate>
        -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rejected_${name}
        -DMASK=${mask} -DEXPECTED=${message}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_rejection.cmake)
  endfunction()
  submoments_rejects(empty_mask "" "the mask is empty")
  submoments_rejects(empty_weight "1/2,,1/2" "malformed mask")
  submoments_rejects(malformed_weight "1/4,3/x,3/4,1/4" "malformed mask")
  submoments_rejects(weights_not_summing_to_2 "1/4,3/4,3/4,1/8" "weights sum to 15/8, not 2")
  submoments_rejects(even_odd_sums_not_1 "1/2,1/4,1/2,1/4,1/2" "even weights sum to 3/2")
  submoments_rejects(asymmetric_mask "1/8,3/4,7/8,1/4" "not symmetric")
  submoments_rejects(mask_too_short "1,1" "fewer than 3 weights")
  submoments_rejects(unexpected_nullspace_dimension "1,0,0,1" "nullspace of E - I")
  submoments_rejects(weights_too_large_for_64_bits
    "-1/1048576,0,524289/1048576,1,524289/1048576,0,-1/1048576" "too large for the solver's 64-bit")
endif()
