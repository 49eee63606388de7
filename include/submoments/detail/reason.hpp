// SPDX-License-Identifier: MIT
#pragma once
// The sentence a result carries besides its status, for the values that carry one
// (detail::carries_reason): the solver's reasons, a mesh's first offending edge.

#include <string>
#include <string_view>

#include "reason_storage.hpp"

namespace submoments::detail {

template <>
struct reason_storage<true> {
    std::string text;
    std::string_view reason() const { return text; }
};

}  // namespace submoments::detail
