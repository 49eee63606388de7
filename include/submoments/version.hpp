// SPDX-License-Identifier: MIT
#pragma once

/// The library version, written here and nowhere else; CMakeLists.txt reads it.
#define SUBMOMENTS_VERSION_MAJOR 1
#define SUBMOMENTS_VERSION_MINOR 0
#define SUBMOMENTS_VERSION_PATCH 0
/// All three in one number, MAJOR * 10000 + MINOR * 100 + PATCH: generated scheme headers
/// record it, and the evaluators refuse a header generated for another version.
#define SUBMOMENTS_VERSION (SUBMOMENTS_VERSION_MAJOR * 10000 + SUBMOMENTS_VERSION_MINOR * 100 + SUBMOMENTS_VERSION_PATCH)
