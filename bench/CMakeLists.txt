# The benchmark program: one executable, every contender in its own file that registers itself.
# Run it through the `ratios` script beside this file, which also prints the table of ratios.
find_package(benchmark REQUIRED)
if(NOT TARGET submoments::rational)
  message(FATAL_ERROR "The benchmarks need GMP (gmpxx) for the exact contender")
endif()

add_executable(submoments-bench
  floor.cpp
  subdivided_polygon.cpp
  submoments_moments.cpp
  submoments_mass.cpp
  submoments_custom.cpp
  submoments_gradient.cpp
  exact.cpp
  surface_mass.cpp)
target_link_libraries(submoments-bench PRIVATE submoments::rational submoments::compiled benchmark::benchmark_main)
target_compile_features(submoments-bench PRIVATE cxx_std_17)

# CI only checks that the program still builds and runs (tiny size, one repetition);
# benchmarks are not tests, so nothing here asserts a time.
if(SUBMOMENTS_BUILD_TESTS)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    add_test(NAME bench.runs_once
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ratios $<TARGET_FILE:submoments-bench> --ci)
    set_tests_properties(bench.runs_once PROPERTIES TIMEOUT 300)
  endif()
endif()
