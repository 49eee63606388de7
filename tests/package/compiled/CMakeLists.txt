# SPDX-License-Identifier: MIT
# A user of the compiled mode: find_package(... COMPONENTS compiled), link submoments::compiled,
# and every unit declares the built-in schemes' kernels instead of compiling them. One unit of
# the same program (headers.cpp) compiles them itself: the two must agree, and mixing is fine.
# Like a game engine: no exceptions, no RTTI, warnings as errors.
cmake_minimum_required(VERSION 3.16)
project(submoments_compiled_consumer LANGUAGES CXX)

find_package(submoments 1.0 CONFIG REQUIRED COMPONENTS compiled)

add_executable(compiled_consumer main.cpp headers.cpp)
target_link_libraries(compiled_consumer PRIVATE submoments::compiled)
target_compile_features(compiled_consumer PRIVATE cxx_std_17)
target_compile_options(compiled_consumer PRIVATE
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Werror;-pedantic-errors;-fno-exceptions;-fno-rtti>")
set_source_files_properties(headers.cpp PROPERTIES COMPILE_OPTIONS "-USUBMOMENTS_COMPILED")

enable_testing()
add_test(NAME compiled_consumer COMMAND compiled_consumer)
