// SPDX-License-Identifier: MIT
// The test main: Catch2, with floating-point exceptions trapping so that an
// accidental NaN, division by zero or overflow fails the test that made it.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "support/fp_traps.hpp"

int main(int argc, char* argv[]) {
    submoments_test::enable_fp_traps();
    return Catch::Session().run(argc, argv);
}
