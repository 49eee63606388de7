# SPDX-License-Identifier: MIT
# The documentation's code blocks, run: every C++ block of README.md and docs/ compiled (and run
# where it is a program, its output compared), every command transcript run against the built
# command. The Python blocks run with the Python package's tests (scripts/test).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: the documentation's code blocks are not checked")
  return()
endif()
file(GLOB _docs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
set(_documents ${PROJECT_SOURCE_DIR}/README.md ${_docs})
set(_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_blocks.py)

if(TARGET submoments_compiled AND TARGET submoments-generate)
  add_test(NAME "docs: every C++ block compiles, and runs as shown"
    COMMAND ${_check} cpp --source ${PROJECT_SOURCE_DIR} --cxx ${CMAKE_CXX_COMPILER}
            --compiled $<TARGET_FILE:submoments_compiled> --generator $<TARGET_FILE:submoments-generate>
            ${_documents})
  set_tests_properties("docs: every C++ block compiles, and runs as shown" PROPERTIES LABELS docs TIMEOUT 900)
endif()
if(TARGET submoments-cli)
  add_test(NAME "docs: every command transcript prints what it shows"
    COMMAND ${_check} console --source ${PROJECT_SOURCE_DIR} --path $<TARGET_FILE_DIR:submoments-cli> ${_documents})
  set_tests_properties("docs: every command transcript prints what it shows" PROPERTIES LABELS docs TIMEOUT 900)
endif()
