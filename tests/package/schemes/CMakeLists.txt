# SPDX-License-Identifier: MIT
# Schemes of your own from the installed package: submoments_add_scheme with the installed
# generator, a family at a tension and a mask.
cmake_minimum_required(VERSION 3.16)
project(submoments_schemes LANGUAGES CXX)

find_package(submoments CONFIG REQUIRED COMPONENTS rational generator)

add_executable(schemes main.cpp)
target_link_libraries(schemes PRIVATE submoments::rational)
target_compile_features(schemes PRIVATE cxx_std_17)
target_compile_options(schemes PRIVATE "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Werror>")
submoments_add_scheme(TARGET schemes NAME four-point-tenth FAMILY four-point TENSION 1/10 DEGREE 2
                      NAMESPACE my::schemes)
submoments_add_scheme(TARGET schemes NAME my_chaikin MASK "1/4,3/4,3/4,1/4" DEGREE 3 EXACT_DEGREE 2)

enable_testing()
add_test(NAME schemes COMMAND schemes)
