# Installation and the CMake package (find_package(submoments)).
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
