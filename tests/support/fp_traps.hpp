// SPDX-License-Identifier: MIT
#pragma once
// Floating-point exception traps for the tests (glibc's feenableexcept).

#include <cfenv>

namespace submoments_test {

inline constexpr int trapped_fp_exceptions = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

inline void enable_fp_traps() {
#if defined(__GLIBC__)
    feenableexcept(trapped_fp_exceptions);
#endif
}

/// Turns the traps off for one scope: for tests that feed non-finite input on purpose.
class fp_traps_off {
public:
    fp_traps_off() {
#if defined(__GLIBC__)
        saved_ = fegetexcept();
        fedisableexcept(trapped_fp_exceptions);
#endif
    }
    ~fp_traps_off() {
#if defined(__GLIBC__)
        std::feclearexcept(FE_ALL_EXCEPT);
        feenableexcept(saved_);
#endif
    }
    fp_traps_off(const fp_traps_off&) = delete;
    fp_traps_off& operator=(const fp_traps_off&) = delete;

private:
    int saved_ = 0;
};

}  // namespace submoments_test
