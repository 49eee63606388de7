# SPDX-License-Identifier: MIT
# The headers, rational.hpp included, from two translation units of one program: no ODR trouble.
cmake_minimum_required(VERSION 3.16)
project(submoments_two_units LANGUAGES CXX)

find_package(submoments CONFIG REQUIRED COMPONENTS rational)

add_executable(two_units main.cpp first.cpp second.cpp)
target_link_libraries(two_units PRIVATE submoments::rational)
target_compile_features(two_units PRIVATE cxx_std_17)
target_compile_options(two_units PRIVATE "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Werror>")

enable_testing()
add_test(NAME two_units COMMAND two_units)
