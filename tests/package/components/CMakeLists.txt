# SPDX-License-Identifier: MIT
# The optional components of the installed package: exact arithmetic and Eigen.
cmake_minimum_required(VERSION 3.16)
project(submoments_components LANGUAGES CXX)

find_package(submoments CONFIG REQUIRED COMPONENTS rational eigen)

add_executable(components main.cpp)
target_link_libraries(components PRIVATE submoments::rational submoments::eigen)
target_compile_features(components PRIVATE cxx_std_17)
target_compile_options(components PRIVATE "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Werror>")

enable_testing()
add_test(NAME components COMMAND components)
