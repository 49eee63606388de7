# SPDX-License-Identifier: MIT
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
  small_curves.cpp
  exact.cpp
  solver.cpp
  surface_mass.cpp)
target_link_libraries(submoments-bench PRIVATE submoments::rational submoments::compiled benchmark::benchmark_main)
target_compile_features(submoments-bench PRIVATE cxx_std_17)

# Box2D 2.4's polygon mass, what the small curves are compared with (optional).
find_package(box2d 2.4 QUIET)
if(box2d_FOUND)
  target_sources(submoments-bench PRIVATE box2d.cpp)
  target_link_libraries(submoments-bench PRIVATE box2d::box2d)
else()
  message(STATUS "submoments: Box2D 2.4 not found: the benchmarks run without box2d_mass")
endif()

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
