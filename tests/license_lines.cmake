# SPDX-License-Identifier: MIT
# Every source file of the project names its license in its first lines:
#   cmake -DSOURCE_DIR=<the sources> -P license_lines.cmake
set(_missing)
foreach(_dir include src generator cli tests bench cmake scripts python examples test_package packaging)
  file(GLOB_RECURSE _files LIST_DIRECTORIES false
    "${SOURCE_DIR}/${_dir}/*.hpp" "${SOURCE_DIR}/${_dir}/*.cpp" "${SOURCE_DIR}/${_dir}/*.py"
    "${SOURCE_DIR}/${_dir}/*.pyi" "${SOURCE_DIR}/${_dir}/*.cmake" "${SOURCE_DIR}/${_dir}/*.in"
    "${SOURCE_DIR}/${_dir}/CMakeLists.txt")
  foreach(_file IN LISTS _files)
    if(_file MATCHES "/fuzz/corpus/|/test_package/build/")
      continue()
    endif()
    file(STRINGS "${_file}" _head LIMIT_COUNT 3)
    if(NOT _head MATCHES "SPDX-License-Identifier: MIT")
      list(APPEND _missing "${_file}")
    endif()
  endforeach()
endforeach()
# And at the top: the build and the Conan recipe.
foreach(_file CMakeLists.txt conanfile.py)
  file(STRINGS "${SOURCE_DIR}/${_file}" _head LIMIT_COUNT 3)
  if(NOT _head MATCHES "SPDX-License-Identifier: MIT")
    list(APPEND _missing "${SOURCE_DIR}/${_file}")
  endif()
endforeach()
if(_missing)
  list(JOIN _missing "\n  " _list)
  message(FATAL_ERROR "no SPDX-License-Identifier line in the first three lines of:\n  ${_list}")
endif()
