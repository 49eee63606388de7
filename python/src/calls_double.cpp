// SPDX-License-Identifier: MIT
// The calls on float64 coordinates, and the speed script's timing of the library's own calls.
#include "calls.hpp"

namespace smpy {
template struct calls<double>;
template struct float_calls<double>;
template struct timing<double>;
}  // namespace smpy
