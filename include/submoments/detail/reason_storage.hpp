// SPDX-License-Identifier: MIT
#pragma once
// Whether a result<V> (status.hpp) carries a sentence of its own, and the storage of it when it
// does not (detail/reason.hpp has the other case).

#include <string_view>
#include <type_traits>

namespace submoments::detail {

/// Whether result<V> carries a sentence of its own besides the status: true for the values of
/// calls whose failures only a sentence explains (the solver's, a mesh's), which allocate
/// anyway; false for the evaluators of curves, whose results stay small and allocation-free.
/// Specialised in the headers that declare such values.
template <class V>
struct carries_reason : std::false_type {};

/// The storage of that sentence: nothing when V carries none. The other case, with a
/// std::string, is in detail/reason.hpp.
template <bool Carries>
struct reason_storage {
    std::string_view reason() const { return {}; }
};

}  // namespace submoments::detail
