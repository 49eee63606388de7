# SPDX-License-Identifier: MIT
# The Conan 2 recipe of submoments: the headers (a header-library; the compiled kernels, the
# generator and the command are not in it), with the option with_gmp for the exact path
# (submoments/rational.hpp), which then requires GMP.
#
#   conan create . --build=missing -nr                       # the headers
#   conan create packaging/conan/gmp-system -nr              # GMP from the system, once
#   conan create . --build=missing -nr -o "submoments/*:with_gmp=True"
#
# Consumers find it through CMakeDeps: find_package(submoments CONFIG REQUIRED) gives
# submoments::submoments and, with with_gmp, submoments::rational (the same target, which then
# brings GMP), as the project's own CMake package names them.
import os
import re

from conan import ConanFile
from conan.tools.build import check_min_cppstd
from conan.tools.files import copy, load
from conan.tools.layout import basic_layout

required_conan_version = ">=2.0"


class SubmomentsConan(ConanFile):
    name = "submoments"
    description = ("Exact area, centroid and second moments of regions bounded by subdivision "
                   "curves, from their control points")
    license = "MIT"
    topics = ("geometry", "moments", "subdivision-curves", "header-only")
    package_type = "header-library"
    settings = "os", "arch", "compiler", "build_type"
    options = {"with_gmp": [True, False]}
    default_options = {"with_gmp": False}
    exports_sources = "include/*", "LICENSE"
    no_copy_source = True
    # One package for every configuration: headers only.
    implements = ["auto_header_only"]

    def set_version(self):
        # The version is written once, in version.hpp.
        text = load(self, os.path.join(self.recipe_folder, "include", "submoments", "version.hpp"))
        parts = []
        for part in ("MAJOR", "MINOR", "PATCH"):
            found = re.search(r"#define SUBMOMENTS_VERSION_%s (\d+)" % part, text)
            parts.append(found.group(1))
        self.version = ".".join(parts)

    def layout(self):
        basic_layout(self, src_folder=".")

    def requirements(self):
        if self.options.with_gmp:
            # gmpxx.h is included by the headers: its headers and libraries reach the consumer
            # (the default for what a header-library requires).
            self.requires("gmp/system")

    def validate(self):
        check_min_cppstd(self, 17)

    def package(self):
        copy(self, "LICENSE", self.source_folder, os.path.join(self.package_folder, "licenses"))
        copy(self, "*", os.path.join(self.source_folder, "include"),
             os.path.join(self.package_folder, "include"))

    def package_info(self):
        self.cpp_info.bindirs = []
        self.cpp_info.libdirs = []
        self.cpp_info.set_property("cmake_file_name", "submoments")
        self.cpp_info.set_property("cmake_target_name", "submoments::submoments")
        self.cpp_info.set_property("pkg_config_name", "submoments")
        if self.options.with_gmp:
            self.cpp_info.set_property("cmake_target_aliases", ["submoments::rational"])
