# SPDX-License-Identifier: MIT
# The test suite. Every test executable links submoments_test_main, whose main
# traps floating-point exceptions (invalid, divide by zero, overflow).
if(POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW)  # test names with spaces and colons
endif()
find_package(Catch2 2 REQUIRED)

add_library(submoments_test_main STATIC support/test_main.cpp)
target_link_libraries(submoments_test_main PUBLIC Catch2::Catch2)
target_include_directories(submoments_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(submoments_test_main PUBLIC cxx_std_17)

# Strict warnings on our test targets only.
function(submoments_strict_warnings target)
  target_compile_options(${target} PRIVATE
    "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Wpedantic;-Wshadow;-Wconversion;-Wno-sign-conversion>")
endfunction()

include(Catch)

add_test(NAME "license: every source file names its license (SPDX)"
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/license_lines.cmake)

foreach(_part tables library cli surfaces docs packaging)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_part}/CMakeLists.txt)
    add_subdirectory(${_part})
  endif()
endforeach()
