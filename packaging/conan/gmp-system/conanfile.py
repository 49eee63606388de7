# SPDX-License-Identifier: MIT
# GMP and its C++ interface as the system has them (Debian: libgmp-dev), as the Conan package
# gmp/system, for the submoments recipe's option with_gmp without a GMP package at hand:
#
#   conan create packaging/conan/gmp-system -nr
#
# It packages no file: the system's gmpxx.pc (pkg-config) says where the headers and the
# libraries are, and consumers link the system's libgmpxx and libgmp (shared).
from conan import ConanFile
from conan.tools.gnu import PkgConfig

required_conan_version = ">=2.0"


class GmpSystemConan(ConanFile):
    name = "gmp"
    version = "system"
    description = "GMP (gmp and gmpxx) from the system, through its pkg-config files"
    license = "LGPL-3.0-or-later OR GPL-2.0-or-later"
    package_type = "shared-library"
    settings = "os", "arch", "compiler", "build_type"

    def package_id(self):
        # Whatever the configuration, the package is the same: a pointer to the system's GMP.
        self.info.clear()

    def package_info(self):
        self.cpp_info.bindirs = []
        self.cpp_info.includedirs = []
        self.cpp_info.libdirs = []
        # gmpxx.pc requires gmp.pc: the libraries are gmpxx then gmp. Directories the compiler
        # and the linker search anyway (/usr/include, the multiarch lib) are left out by pkg-config.
        PkgConfig(self, "gmpxx").fill_cpp_info(self.cpp_info, is_system=True)
        self.cpp_info.set_property("cmake_file_name", "gmp")
        self.cpp_info.set_property("cmake_target_name", "gmp::gmp")
        self.cpp_info.set_property("pkg_config_name", "gmpxx")
