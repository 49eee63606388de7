# SPDX-License-Identifier: MIT
# The submoments command. Needs GMP (gmpxx) for --exact. Installed as the component "command".
if(NOT TARGET submoments::rational)
  message(FATAL_ERROR "The submoments command needs GMP with C++ support (Debian: libgmp-dev), "
                      "or configure with -DSUBMOMENTS_BUILD_CLI=OFF")
endif()

# Everything but main, so that the tests can link the parser and the writers.
add_library(submoments_cli_core STATIC arguments.cpp number.cpp points.cpp option_values.cpp output.cpp svg.cpp
            output_file.cpp usage_text.cpp tension_samples.cpp family_figures.cpp trace_options.cpp trace.cpp trace_output.cpp
            trace_svg.cpp trace_command.cpp edit_command.cpp edit_svg.cpp
            obj_reader.cpp surface_command.cpp surface_svg.cpp)
target_include_directories(submoments_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)  # the trace solves its tensions on every core
target_link_libraries(submoments_cli_core PUBLIC submoments::rational Threads::Threads)
# With the kernels compiled once (submoments::compiled), the command's units compile in seconds.
if(TARGET submoments::compiled)
  target_link_libraries(submoments_cli_core PUBLIC submoments::compiled)
endif()
target_compile_features(submoments_cli_core PUBLIC cxx_std_17)
target_compile_options(submoments_cli_core PRIVATE
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Wpedantic;-Wshadow>")

add_executable(submoments-cli main.cpp)
set_target_properties(submoments-cli PROPERTIES OUTPUT_NAME submoments)
target_link_libraries(submoments-cli PRIVATE submoments_cli_core)
target_compile_options(submoments-cli PRIVATE
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Wpedantic;-Wshadow>")
if(SUBMOMENTS_INSTALL)
  install(TARGETS submoments-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT command)
endif()

