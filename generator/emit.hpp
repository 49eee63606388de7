// SPDX-License-Identifier: MIT
#pragma once
// Writing a solved scheme as C++ headers: data only, no code.

#include "schemes.hpp"

#include <submoments/solver/scheme.hpp>

#include <string>
#include <vector>

namespace generator {

/// <stem>.hpp: the tag of the scheme with its double table.
std::string tag_header(const scheme_spec& scheme, const submoments::solver::solved_scheme& solved);
/// <stem>_exact.hpp: the exact coefficients, as the tag's nested struct `exact`.
std::string exact_header(const scheme_spec& scheme, const submoments::solver::solved_scheme& solved);
/// <stem>_tensor.hpp (test data): the per-facet tensors A and X of the paper, exact.
std::string tensor_header(const scheme_spec& scheme, const submoments::solver::solved_scheme& solved);

/// builtin.hpp and builtin_exact.hpp: every scheme's header and for_each_scheme, in list order.
std::string registry_header(const std::vector<scheme_spec>& schemes);
std::string exact_registry_header(const std::vector<scheme_spec>& schemes);
/// tensors.hpp (test data): every scheme's tensor header and a list of them.
std::string tensor_registry_header(const std::vector<scheme_spec>& schemes);

}  // namespace generator
