# SPDX-License-Identifier: MIT
# Fuzz targets (libFuzzer, Clang): the command's point reader and the library's entry points,
# under AddressSanitizer and UndefinedBehaviorSanitizer. Each runs from the seed corpus in
# corpus/ for SUBMOMENTS_FUZZ_SECONDS as a test (label fuzz); a finding fails it and leaves the
# input as crash-* in the test's working folder.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SUBMOMENTS_FUZZ needs Clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
endif()
if(NOT TARGET submoments::rational)
  message(FATAL_ERROR "the fuzz targets need GMP with C++ support (Debian: libgmp-dev)")
endif()
set(SUBMOMENTS_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz test runs")

set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_executable(fuzz_parse_points parse_points.cpp ${PROJECT_SOURCE_DIR}/cli/common/points.cpp ${PROJECT_SOURCE_DIR}/cli/common/number.cpp)
target_include_directories(fuzz_parse_points PRIVATE ${PROJECT_SOURCE_DIR}/cli)
add_executable(fuzz_evaluate evaluate.cpp)
foreach(_target fuzz_parse_points fuzz_evaluate)
  target_link_libraries(${_target} PRIVATE submoments::rational)
  target_compile_features(${_target} PRIVATE cxx_std_17)
  target_compile_options(${_target} PRIVATE ${_fuzz_flags})
  target_link_options(${_target} PRIVATE ${_fuzz_flags})
  string(REPLACE "fuzz_" "" _name ${_target})
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/${_name})
  file(MAKE_DIRECTORY ${_work}/found)  # new inputs go here, not into the seed corpus
  add_test(NAME fuzz.${_name}
    COMMAND ${_target} -max_total_time=${SUBMOMENTS_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=4096
            ${_work}/found ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_name})
  set_tests_properties(fuzz.${_name} PROPERTIES LABELS fuzz WORKING_DIRECTORY ${_work}
    TIMEOUT 600)
endforeach()
