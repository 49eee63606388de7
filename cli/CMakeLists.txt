# SPDX-License-Identifier: MIT
# The submoments command. Needs GMP (gmpxx) for --exact. Installed as the component "command".
if(NOT TARGET submoments::rational)
  message(FATAL_ERROR "The submoments command needs GMP with C++ support (Debian: libgmp-dev), "
                      "or configure with -DSUBMOMENTS_BUILD_CLI=OFF")
endif()

# Everything but main, so that the tests can link the parser and the writers.
# By part: what every subcommand shares (reading points and options, printing, pictures), the
# moments of curves (the command itself), trace, edit and surface.
add_library(submoments_cli_core STATIC
  common/arguments.cpp common/number.cpp common/points.cpp common/option_values.cpp common/output.cpp
  common/output_file.cpp common/usage_text.cpp
  moments/moments_command.cpp moments/svg.cpp
  trace/tension_samples.cpp trace/family_figures.cpp trace/trace_options.cpp trace/trace.cpp
  trace/trace_output.cpp trace/trace_svg.cpp trace/trace_command.cpp
  edit/edit_command.cpp edit/edit_svg.cpp
  surface/obj_reader.cpp surface/surface_command.cpp surface/surface_svg.cpp)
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

