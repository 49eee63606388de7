# SPDX-License-Identifier: MIT
# submoments_add_scheme: a scheme of your own, generated when the target builds.
#
#   submoments_add_scheme(TARGET tgt NAME name
#                         (FAMILY family TENSION w | MASK a0,..,am)
#                         [DEGREE d] [EXACT_DEGREE e] [NAMESPACE ns])
#
# runs submoments-generate (the target submoments::generate) at build time, writing
# <stem>.hpp (the scheme value ns::<stem>, of type ns::<stem>_scheme, with its double table)
# and <stem>_exact.hpp (its exact table,
# for mpq_class points) into ${CMAKE_CURRENT_BINARY_DIR}/submoments_schemes/<tgt>/, where <stem>
# is NAME with '-' as '_'. The headers become sources of tgt, so they are written before tgt
# compiles and again when the generator changes, and that folder is on tgt's include path.
#
#   NAME       the scheme's name (letters, digits, '_' and '-'), also the scheme's `name` member
#   FAMILY     a family of the generator (submoments-generate --help lists them) ...
#   TENSION    ... at this tension, an integer or a fraction such as 1/10
#   MASK       or the mask a0 .. am itself: a CMake list or one comma-separated string
#   DEGREE     the largest moment degree p + q in the tables, 0 to 4 (default 2)
#   EXACT_DEGREE  the exact table's, at most DEGREE (default DEGREE): exact tables grow fast
#              with the degree and the support (the six-point scheme's would be 31 MB at 3)
#   NAMESPACE  the scheme's namespace (default submoments_schemes)
#
# Call it in the CMakeLists.txt that defines tgt (an executable or a library with sources).
# tgt links submoments::submoments (or submoments::rational for the exact table) as usual.
# The generator comes with find_package(submoments CONFIG REQUIRED COMPONENTS generator), or
# with add_subdirectory/FetchContent of the submoments sources when GMP is found.

function(submoments_add_scheme)
  cmake_parse_arguments(PARSE_ARGV 0 _scheme "" "TARGET;NAME;FAMILY;TENSION;DEGREE;EXACT_DEGREE;NAMESPACE" "MASK")
  if(_scheme_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "submoments_add_scheme: unexpected arguments \"${_scheme_UNPARSED_ARGUMENTS}\".")
  endif()
  if(_scheme_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "submoments_add_scheme: ${_scheme_KEYWORDS_MISSING_VALUES} given without a value.")
  endif()

  if(NOT DEFINED _scheme_TARGET)
    message(FATAL_ERROR "submoments_add_scheme: TARGET is required (the target whose sources include the scheme).")
  endif()
  if(NOT TARGET ${_scheme_TARGET})
    message(FATAL_ERROR "submoments_add_scheme: TARGET ${_scheme_TARGET} is not a target; "
      "call submoments_add_scheme after add_executable or add_library.")
  endif()
  get_target_property(_aliased ${_scheme_TARGET} ALIASED_TARGET)
  if(_aliased)
    set(_scheme_TARGET ${_aliased})
  endif()
  get_target_property(_type ${_scheme_TARGET} TYPE)
  get_target_property(_imported ${_scheme_TARGET} IMPORTED)
  if(_imported OR _type STREQUAL "INTERFACE_LIBRARY")
    message(FATAL_ERROR "submoments_add_scheme: TARGET ${_scheme_TARGET} must be an executable or a library "
      "built here that compiles sources (not IMPORTED, not INTERFACE).")
  endif()
  get_target_property(_target_dir ${_scheme_TARGET} SOURCE_DIR)
  if(NOT _target_dir STREQUAL CMAKE_CURRENT_SOURCE_DIR)
    message(FATAL_ERROR "submoments_add_scheme: call it in the CMakeLists.txt that defines "
      "TARGET ${_scheme_TARGET} (${_target_dir}), so that the target builds the headers.")
  endif()

  if(NOT DEFINED _scheme_NAME)
    message(FATAL_ERROR "submoments_add_scheme: NAME is required (the scheme's name, e.g. NAME my-scheme).")
  endif()
  string(REPLACE "-" "_" _stem "${_scheme_NAME}")
  if(NOT _stem MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "submoments_add_scheme: NAME \"${_scheme_NAME}\" is not a C++ identifier "
      "(letters, digits, '_' and '-', not starting with a digit).")
  endif()

  if(NOT DEFINED _scheme_NAMESPACE)
    set(_scheme_NAMESPACE submoments_schemes)
  endif()
  if(NOT _scheme_NAMESPACE MATCHES "^[A-Za-z_][A-Za-z0-9_]*(::[A-Za-z_][A-Za-z0-9_]*)*$")
    message(FATAL_ERROR "submoments_add_scheme: NAMESPACE \"${_scheme_NAMESPACE}\" is not a C++ namespace name.")
  endif()

  if(NOT DEFINED _scheme_DEGREE)
    set(_scheme_DEGREE 2)
  endif()
  if(NOT _scheme_DEGREE MATCHES "^[0-4]$")
    message(FATAL_ERROR "submoments_add_scheme: DEGREE is 0 to 4, not \"${_scheme_DEGREE}\".")
  endif()
  if(NOT DEFINED _scheme_EXACT_DEGREE)
    set(_scheme_EXACT_DEGREE ${_scheme_DEGREE})
  endif()
  if(NOT _scheme_EXACT_DEGREE MATCHES "^[0-4]$" OR _scheme_EXACT_DEGREE GREATER _scheme_DEGREE)
    message(FATAL_ERROR "submoments_add_scheme: EXACT_DEGREE is 0 to DEGREE (${_scheme_DEGREE}), "
      "not \"${_scheme_EXACT_DEGREE}\".")
  endif()

  # The scheme: a family at a tension, or a mask.
  if(DEFINED _scheme_FAMILY AND DEFINED _scheme_MASK)
    message(FATAL_ERROR "submoments_add_scheme: scheme ${_scheme_NAME} takes FAMILY with TENSION, or MASK, not both.")
  elseif(DEFINED _scheme_FAMILY)
    if(NOT DEFINED _scheme_TENSION)
      message(FATAL_ERROR "submoments_add_scheme: scheme ${_scheme_NAME}: FAMILY ${_scheme_FAMILY} needs TENSION "
        "(e.g. TENSION 1/16).")
    endif()
    set(_scheme_arguments --family ${_scheme_FAMILY} --tension ${_scheme_TENSION})
  elseif(DEFINED _scheme_MASK)
    if(DEFINED _scheme_TENSION)
      message(FATAL_ERROR "submoments_add_scheme: scheme ${_scheme_NAME}: TENSION goes with FAMILY, not with MASK.")
    endif()
    string(REPLACE ";" "," _mask "${_scheme_MASK}")
    set(_scheme_arguments --mask ${_mask})
  else()
    message(FATAL_ERROR "submoments_add_scheme: scheme ${_scheme_NAME} needs FAMILY and TENSION, or MASK "
      "(e.g. MASK 1/4,3/4,3/4,1/4).")
  endif()

  if(NOT TARGET submoments::generate)
    message(FATAL_ERROR "submoments_add_scheme: the generator submoments::generate is missing; ask for it with "
      "find_package(submoments CONFIG REQUIRED COMPONENTS generator), or, with the submoments "
      "sources in the build, install GMP (gmpxx) and keep SUBMOMENTS_BUILD_GENERATOR on.")
  endif()

  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/submoments_schemes/${_scheme_TARGET})
  set(_headers ${_dir}/${_stem}.hpp ${_dir}/${_stem}_exact.hpp)
  add_custom_command(
    OUTPUT ${_headers}
    COMMAND submoments::generate ${_scheme_arguments} --degree ${_scheme_DEGREE}
            --exact-degree ${_scheme_EXACT_DEGREE}
            --name ${_scheme_NAME} --namespace ${_scheme_NAMESPACE} --out ${_dir}
    DEPENDS submoments::generate
    COMMENT "Generating the submoments scheme ${_scheme_NAMESPACE}::${_stem}"
    VERBATIM)
  target_sources(${_scheme_TARGET} PRIVATE ${_headers})
  target_include_directories(${_scheme_TARGET} PRIVATE ${_dir})
endfunction()
