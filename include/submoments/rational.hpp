// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Exact moments for mpq_class coordinates (GMP's C++ interface, link gmpxx and gmp, or the
/// CMake target submoments::rational). Include it besides, or instead of, submoments.hpp;
/// then every evaluator accepts points with mpq_class coordinates and returns exact values:
///
///     std::vector<std::array<mpq_class, 2>> whale = {{0, 0}, {2, 0}, {2, 1}, {mpq_class(1, 3), mpq_class(1, 4)}, {0, 1}};
///     auto a = submoments::area(submoments::cubic_bspline, whale);   // exactly 8/9
///
/// The exceptions to exactness need square roots and arc tangents: principal_axes() of a
/// mass_data, solid_mass_data::principal_moments (those of the xy block, for
/// extruded_mass_properties) and principal_axes, and shape_moment_set::nu30, nu21, nu12, nu03 (through sqrt(m00), exact when
/// m00 is the square of a rational). They are computed in double from the exact values (scaled
/// by a power of two into the range of double, and back exactly) and stored as the mpq_class of
/// that result: about 16 significant digits, at any magnitude.

#include <gmpxx.h>

#include "detail/exact/rational_evaluator.hpp"
#include "submoments.hpp"
#include "tables/builtin_exact.hpp"
