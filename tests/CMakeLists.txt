# The test suite. Every test executable links submoments_test_main, whose main
# traps floating-point exceptions (invalid, divide by zero, overflow).
find_package(Catch2 2 REQUIRED)

add_library(submoments_test_main STATIC support/test_main.cpp)
target_link_libraries(submoments_test_main PUBLIC Catch2::Catch2)
target_include_directories(submoments_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(submoments_test_main PUBLIC cxx_std_17)

# Strict warnings on our test targets only.
function(submoments_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endfunction()

include(Catch)

foreach(_part tables library cli surfaces)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_part}/CMakeLists.txt)
    add_subdirectory(${_part})
  endif()
endforeach()
