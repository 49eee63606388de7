#pragma once

/// The library version, written here and nowhere else; CMakeLists.txt reads it.
#define SUBMOMENTS_VERSION_MAJOR 0
#define SUBMOMENTS_VERSION_MINOR 1
#define SUBMOMENTS_VERSION_PATCH 0
