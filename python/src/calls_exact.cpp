// SPDX-License-Identifier: MIT
// The calls on exact rational coordinates (mpq_class), when the module is built with GMP.
#include "calls.hpp"

namespace smpy {
#ifdef SUBMOMENTS_PYTHON_EXACT
template struct calls<exact_t>;
#endif
}  // namespace smpy
