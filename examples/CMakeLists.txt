# SPDX-License-Identifier: MIT
# Examples with real physics engines: a body whose outline is a closed cubic B-spline, its mass
# from submoments and its collision shape from the subdivided curve. Each is built when its
# engine is found and runs as a test that passes only when every check it prints passes.
if(POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW)  # test names with spaces and colons
endif()

# Box2D 2.4 (Debian: libbox2d-dev): its CMake package, else its header and library. Box2D 3 is
# another API (no b2Body), so neither finds it: the package's version must be 2.x and the header
# is 2.4's.
find_package(box2d 2.4 CONFIG QUIET)
if(NOT box2d_FOUND)
  find_path(SUBMOMENTS_BOX2D_INCLUDE_DIR box2d/b2_body.h)
  find_library(SUBMOMENTS_BOX2D_LIBRARY box2d)
  if(SUBMOMENTS_BOX2D_INCLUDE_DIR AND SUBMOMENTS_BOX2D_LIBRARY)
    add_library(box2d::box2d UNKNOWN IMPORTED)
    set_target_properties(box2d::box2d PROPERTIES IMPORTED_LOCATION "${SUBMOMENTS_BOX2D_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${SUBMOMENTS_BOX2D_INCLUDE_DIR}")
  endif()
endif()

if(TARGET box2d::box2d)
  add_executable(example_box2d box2d/main.cpp)
  target_link_libraries(example_box2d PRIVATE submoments::submoments box2d::box2d)
  submoments_strict_warnings(example_box2d)
  add_test(NAME "example: box2d body from a cubic B-spline" COMMAND example_box2d)
  set_tests_properties("example: box2d body from a cubic B-spline" PROPERTIES LABELS examples)
else()
  message(STATUS "submoments: Box2D 2.4 not found: no Box2D example")
endif()

# Chipmunk2D 7 (Debian: libchipmunk-dev) ships no CMake package: its header and library, and the
# major version from chipmunk.h.
find_path(SUBMOMENTS_CHIPMUNK_INCLUDE_DIR chipmunk/chipmunk.h)
find_library(SUBMOMENTS_CHIPMUNK_LIBRARY chipmunk)
set(_chipmunk_major "")
if(SUBMOMENTS_CHIPMUNK_INCLUDE_DIR)
  file(STRINGS "${SUBMOMENTS_CHIPMUNK_INCLUDE_DIR}/chipmunk/chipmunk.h" _chipmunk_major
       REGEX "#define CP_VERSION_MAJOR ")
endif()

if(SUBMOMENTS_CHIPMUNK_LIBRARY AND _chipmunk_major MATCHES "CP_VERSION_MAJOR 7$")
  add_executable(example_chipmunk chipmunk/main.cpp)
  target_include_directories(example_chipmunk SYSTEM PRIVATE "${SUBMOMENTS_CHIPMUNK_INCLUDE_DIR}")
  target_link_libraries(example_chipmunk PRIVATE submoments::submoments "${SUBMOMENTS_CHIPMUNK_LIBRARY}")
  submoments_strict_warnings(example_chipmunk)
  add_test(NAME "example: chipmunk body from a cubic B-spline" COMMAND example_chipmunk)
  set_tests_properties("example: chipmunk body from a cubic B-spline" PROPERTIES LABELS examples)
else()
  message(STATUS "submoments: Chipmunk2D 7 not found: no Chipmunk example")
endif()
