// SPDX-License-Identifier: MIT
// The calls on float32 coordinates: the library's float path (computed in double, rounded once).
#include "calls.hpp"

namespace smpy {
template struct calls<float>;
template struct float_calls<float>;
}  // namespace smpy
