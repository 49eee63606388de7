// SPDX-License-Identifier: MIT
#pragma once
// The values of a moment set (moment_set, central_moment_set, solid_moment_set) in their order
// (moment_index, solid_moment_index), for the detail code that fills and reads them; the public
// interface of a set is its (p, q) or (p, q, r).

namespace submoments::detail {

struct moment_values {
    template <class Set>
    static auto& of(Set& set) {
        return set.values_;
    }
    template <class Set>
    static const auto& of(const Set& set) {
        return set.values_;
    }
};

}  // namespace submoments::detail
