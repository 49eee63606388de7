# SPDX-License-Identifier: MIT
# Where GMP's C++ interface is: the one lookup behind submoments::rational, in the build tree
# (CMakeLists.txt includes this file) and in the installed package (submoments-config.cmake
# includes its installed copy when COMPONENTS rational is asked for).
#
# Sets SUBMOMENTS_GMP_FOUND, and, when it is true, SUBMOMENTS_GMP_INCLUDE_DIRS (gmpxx.h) and
# SUBMOMENTS_GMP_LIBRARIES (gmpxx, then gmp). The paths are cache entries, found once and
# settable by hand: SUBMOMENTS_GMPXX_INCLUDE_DIR, SUBMOMENTS_GMPXX_LIBRARY, SUBMOMENTS_GMP_LIBRARY.
find_path(SUBMOMENTS_GMPXX_INCLUDE_DIR gmpxx.h)
find_library(SUBMOMENTS_GMPXX_LIBRARY gmpxx)
find_library(SUBMOMENTS_GMP_LIBRARY gmp)
if(SUBMOMENTS_GMPXX_INCLUDE_DIR AND SUBMOMENTS_GMPXX_LIBRARY AND SUBMOMENTS_GMP_LIBRARY)
  set(SUBMOMENTS_GMP_FOUND TRUE)
  set(SUBMOMENTS_GMP_INCLUDE_DIRS "${SUBMOMENTS_GMPXX_INCLUDE_DIR}")
  set(SUBMOMENTS_GMP_LIBRARIES "${SUBMOMENTS_GMPXX_LIBRARY};${SUBMOMENTS_GMP_LIBRARY}")
else()
  set(SUBMOMENTS_GMP_FOUND FALSE)
  unset(SUBMOMENTS_GMP_INCLUDE_DIRS)
  unset(SUBMOMENTS_GMP_LIBRARIES)
endif()
