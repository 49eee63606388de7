# SPDX-License-Identifier: MIT
# Tests of the surface functions (surface.hpp, polyhedron.hpp, surface_subdivision.hpp, mesh.hpp)
# and of their generated tables; test names read "surface: what it checks".
if(POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW)
endif()
if(NOT TARGET submoments::rational)
  message(FATAL_ERROR "the surface tests need GMP with C++ support (Debian: libgmp-dev)")
endif()

add_executable(submoments_surface_tests
  mesh_input.cpp
  subdivision.cpp
  polyhedron.cpp
  patches.cpp
  moments.cpp
  mass_properties.cpp
  robustness.cpp)
target_link_libraries(submoments_surface_tests PRIVATE submoments::submoments submoments::rational submoments_test_main)
target_include_directories(submoments_surface_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(submoments_surface_tests PRIVATE
  SUBMOMENTS_SURFACE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Exact arithmetic on whole meshes: optimised in every build type.
target_compile_options(submoments_surface_tests PRIVATE -O2)
submoments_strict_warnings(submoments_surface_tests)
catch_discover_tests(submoments_surface_tests)

if(TARGET submoments-generate)
  # The checked-in surface tables are exactly what the generator writes now.
  add_test(NAME "surface: the generated tables equal the checked-in ones"
    COMMAND ${CMAKE_COMMAND}
      -DGENERATOR=$<TARGET_FILE:submoments-generate>
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/regenerated
      -DCHECKED_IN=${PROJECT_SOURCE_DIR}/include/submoments/tables/surfaces
      -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_regenerated.cmake)
  set_tests_properties("surface: the generated tables equal the checked-in ones" PROPERTIES TIMEOUT 600)
endif()

# The command's part: its OBJ reader (unit tests) and the command itself (a Python script).
if(TARGET submoments_cli_core)
  add_executable(submoments_surface_cli_tests obj_reader.cpp)
  target_link_libraries(submoments_surface_cli_tests PRIVATE submoments_cli_core submoments_test_main)
  submoments_strict_warnings(submoments_surface_cli_tests)
  catch_discover_tests(submoments_surface_cli_tests)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    foreach(_check values json exact bad_input svg)
      add_test(NAME "surface: the command, ${_check}"
               COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_surface_command.py ${_check}
                       $<TARGET_FILE:submoments-cli> ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/work)
      set_tests_properties("surface: the command, ${_check}" PROPERTIES TIMEOUT 120)
    endforeach()
  endif()
endif()
