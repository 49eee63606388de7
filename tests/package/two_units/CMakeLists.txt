# The headers included from two translation units of one program: no ODR trouble.
cmake_minimum_required(VERSION 3.16)
project(submoments_two_units LANGUAGES CXX)

find_package(submoments CONFIG REQUIRED)

add_executable(two_units main.cpp first.cpp second.cpp)
target_link_libraries(two_units PRIVATE submoments::submoments)
target_compile_features(two_units PRIVATE cxx_std_17)
target_compile_options(two_units PRIVATE -Wall -Wextra -Werror -fno-exceptions -fno-rtti)

enable_testing()
add_test(NAME two_units COMMAND two_units)
