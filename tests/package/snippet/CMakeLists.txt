# SPDX-License-Identifier: MIT
# The 1.0 call shape, as the issue that made it wrote it down, against the installed package:
# every call compiles and gives the values version 0.3's calls gave for the same points.
cmake_minimum_required(VERSION 3.16)
project(submoments_snippet LANGUAGES CXX)

find_package(submoments 1.0 CONFIG REQUIRED COMPONENTS rational)

add_executable(snippet main.cpp)
target_link_libraries(snippet PRIVATE submoments::rational)
target_compile_features(snippet PRIVATE cxx_std_17)

enable_testing()
add_test(NAME snippet COMMAND snippet)
