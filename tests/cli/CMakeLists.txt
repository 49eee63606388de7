# SPDX-License-Identifier: MIT
# Tests of the submoments command: unit tests of its parser (Catch2) and tests that run the
# executable (a Python 3 script, standard library only).
if(NOT TARGET submoments-cli)
  return()  # configured with SUBMOMENTS_BUILD_CLI=OFF
endif()

add_executable(test_cli_parsing test_arguments.cpp test_number.cpp test_points.cpp test_option_values.cpp test_tension_samples.cpp
               test_trace_options.cpp test_edit_options.cpp)
target_link_libraries(test_cli_parsing PRIVATE submoments_cli_core submoments_test_main)
submoments_strict_warnings(test_cli_parsing)
catch_discover_tests(test_cli_parsing TEST_PREFIX "cli.")

# The command installs as its own component and runs from there (check_install.cmake).
if(SUBMOMENTS_INSTALL)
  if(TARGET submoments-generate)
    set(_with_generator ON)
  else()
    set(_with_generator OFF)
  endif()
  add_test(NAME cli.installed
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install -DVERSION=${PROJECT_VERSION}
                   -DWITH_GENERATOR=${_with_generator}
                   -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
  set_tests_properties(cli.installed PROPERTIES TIMEOUT 120)
endif()

find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: the tests that run the submoments command are skipped")
  return()
endif()
foreach(_check paper_values json exact_and_double bad_input svg overflow run_time trace shape_and_extrusion holes edit)
  add_test(NAME cli.command.${_check}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_command.py ${_check}
                   $<TARGET_FILE:submoments-cli> ${PROJECT_SOURCE_DIR}/cli/examples
                   ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(cli.command.${_check} PROPERTIES TIMEOUT 120)
endforeach()
