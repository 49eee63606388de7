// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The built-in subdivision schemes, as values, each at its default tension.
///
/// A scheme is the first argument of every evaluator, e.g.
/// `submoments::moments<2>(submoments::chaikin, points)`. The values and their types
/// (`submoments::chaikin` of type `submoments::chaikin_scheme`) are generated with their tables
/// (tables/builtin.hpp lists them; `for_each_scheme(f)` visits them in order), and so are those
/// of schemes of your own (`submoments-generate --name ...`; custom.hpp solves one at run time,
/// a custom_scheme passed the same way). Every generated scheme type has
///   - `name`: the command-line name, e.g. "cubic-bspline";
///   - `support`: m, the number of consecutive control points that determine one facet;
///   - `max_degree`: the largest moment degree p + q its double table holds (every tag: 3);
///   - `exact_max_degree`: the same for its exact table (mpq_class points): max_degree, except
///     six_point's, 2 (its exact degree-3 table would be 31 MB);
///   - `tension`: the tension parameter as an exact fraction, e.g. "1/32" ("" when none);
///   - `bspline_order`: m when its facets are uniform B-spline pieces, else 0;
/// and its double table (the generated arrays `mask_numerators`, `term_begin`, ...).

#include "tables/builtin.hpp"
