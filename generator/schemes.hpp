// SPDX-License-Identifier: MIT
#pragma once
// The built-in schemes: the one list the library, the command, the benchmarks and the tests
// take their schemes from, through the registry the generator writes (tables/builtin.hpp).

#include <gmpxx.h>

#include <string>
#include <vector>

namespace generator {

/// One scheme to write tables for.
struct scheme_spec {
    std::string stem;         ///< tag and file name, e.g. "dual_three_point"
    std::string name;         ///< command-line name, e.g. "dual-three-point"
    std::string space;        ///< the namespace of the tag, e.g. "submoments"
    std::string description;  ///< one line for the tag's documentation
    std::string tension;      ///< "1/32", or "" for a scheme without tension
    std::vector<mpq_class> mask;  ///< a_0 .. a_m, as given (the solver trims zero ends)
    int max_degree = 0;       ///< double tables are written for d = 0 .. max_degree
    int exact_max_degree = 0; ///< exact tables and tensors for d = 0 .. exact_max_degree (<= max_degree)
};

/// The built-in schemes, in the order the library lists them. Add a scheme here (a mask, or a
/// family of masks.hpp with its tension) and regenerate: everything else follows.
std::vector<scheme_spec> builtin_schemes();

}  // namespace generator
