// SPDX-License-Identifier: MIT
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "units.hpp"

int main() {
    // The whale's areas from the paper.
    const std::map<std::string, mpq_class> expected = {
        {"linear", mpq_class(5, 4)},
        {"chaikin", mpq_class(17, 16)},
        {"cubic-bspline", mpq_class(8, 9)},
        {"dual-three-point", mpq_class(1456445, 850944)},
        {"four-point", mpq_class(446389, 266112)},
        {"dual-c2-four-point", mpq_class("1039624553635/653968982016")},
        {"six-point", mpq_class("9289987092625307/5099514025231584")}};
    int failures = 0;
    const auto fail = [&](const unit_result& r, const char* what) {
        std::printf("FAILED: %s: %s\n", r.scheme.c_str(), what);
        ++failures;
    };
    auto all = evaluate_in_first();
    const auto second = evaluate_in_second();
    all.insert(all.end(), second.begin(), second.end());
    std::map<std::string, int> seen;
    for (const auto& r : all) {
        ++seen[r.scheme];
        const auto e = expected.find(r.scheme);
        if (e == expected.end()) {
            fail(r, "unknown scheme");
            continue;
        }
        if (r.exact_area != e->second) fail(r, "exact area");
        if (!(std::fabs(r.area - e->second.get_d()) <= 1e-15 * e->second.get_d())) fail(r, "double area");
        const double mu20 = r.exact_mu20.get_d();
        if (!(mu20 > 0) || !(std::fabs(r.mu20 - mu20) <= 1e-14 * mu20)) fail(r, "central moment");
    }
    if (seen.size() != 7 || seen["cubic-bspline"] != 2) {
        std::printf("FAILED: expected seven schemes, cubic-bspline from both units\n");
        ++failures;
    }
    if (all[2].exact_area != all[3].exact_area || all[2].area != all[3].area) {
        std::printf("FAILED: the two units disagree on cubic-bspline\n");
        ++failures;
    }
    if (failures == 0) std::printf("two_units: all checks passed\n");
    return failures == 0 ? 0 : 1;
}
