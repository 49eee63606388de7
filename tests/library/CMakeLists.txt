# Tests of the public headers, one file per header; test names read "header: what it checks".
if(POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW)  # test names with spaces and colons
endif()
set(_library_tests
  status.cpp
  schemes.cpp
  moments.cpp
  area.cpp
  centroid.cpp
  central_moments.cpp
  mass_properties.cpp
  subdivide.cpp
  holes.cpp)
if(TARGET submoments::rational)
  list(APPEND _library_tests rational.cpp custom.cpp tension_function.cpp)
endif()
if(TARGET submoments::eigen)
  list(APPEND _library_tests eigen.cpp)
endif()

add_executable(submoments_library_tests ${_library_tests})
target_link_libraries(submoments_library_tests PRIVATE submoments::submoments submoments_test_main)
if(TARGET submoments::rational)
  target_link_libraries(submoments_library_tests PRIVATE submoments::rational)
  target_compile_definitions(submoments_library_tests PRIVATE SUBMOMENTS_TEST_RATIONAL=1)
endif()
if(TARGET submoments::eigen)
  target_link_libraries(submoments_library_tests PRIVATE submoments::eigen)
endif()
target_include_directories(submoments_library_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
submoments_strict_warnings(submoments_library_tests)
catch_discover_tests(submoments_library_tests)

# Readable compile errors: each snippet must fail to compile with its static_assert message.
foreach(_case
    "degree_too_high|D exceeds the largest moment degree"
    "unsupported_points|points must be a contiguous range"
    "unsupported_coordinate|coordinates must be float, double")
  string(REPLACE "|" ";" _case "${_case}")
  list(GET _case 0 _name)
  list(GET _case 1 _message)
  add_test(NAME "moments: ${_name} is a readable compile error"
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
      -I${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/compile_errors/${_name}.cpp)
  set_tests_properties("moments: ${_name} is a readable compile error" PROPERTIES
    PASS_REGULAR_EXPRESSION "${_message}")
endforeach()

# The installed package, used the way a consumer uses it.
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/package-prefix)
add_test(NAME "package: install into a prefix"
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_prefix})
set_tests_properties("package: install into a prefix" PROPERTIES FIXTURES_SETUP submoments_package)

set(_consumers consumer)
if(TARGET submoments::rational)
  list(APPEND _consumers two_units)
endif()
if(TARGET submoments::rational AND TARGET submoments::eigen)
  list(APPEND _consumers components)
endif()
foreach(_consumer IN LISTS _consumers)
  add_test(NAME "package: ${_consumer} builds and runs"
    COMMAND ${CMAKE_CTEST_COMMAND}
      --build-and-test ${PROJECT_SOURCE_DIR}/tests/package/${_consumer}
                       ${CMAKE_CURRENT_BINARY_DIR}/package-${_consumer}
      --build-generator ${CMAKE_GENERATOR}
      --build-makeprogram ${CMAKE_MAKE_PROGRAM}
      --build-options -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                      -DCMAKE_BUILD_TYPE=Release
      --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
  set_tests_properties("package: ${_consumer} builds and runs" PROPERTIES FIXTURES_REQUIRED submoments_package)
endforeach()
