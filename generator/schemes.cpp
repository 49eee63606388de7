#include "schemes.hpp"

#include <sstream>

namespace generator {

namespace {

mpq_class q(long num, long den = 1) {
    mpq_class r(num, den);
    r.canonicalize();
    return r;
}

}  // namespace

std::vector<scheme_spec> builtin_schemes() {
    // Masks from the table of schemes in the paper's notes; ω at its default.
    const mpq_class w3 = q(1, 32);   // dual three-point (Hormann/Sabin)
    const mpq_class w4 = q(1, 16);   // interpolatory four-point
    const mpq_class wc = q(1, 128);  // dual C2 four-point
    const mpq_class w6 = q(1, 96);   // interpolatory six-point (Weissman)
    std::vector<scheme_spec> s;
    s.push_back({"linear", "", {q(1, 2), q(1), q(1, 2)}, 3});
    s.push_back({"chaikin", "", {q(1, 4), q(3, 4), q(3, 4), q(1, 4)}, 3});
    s.push_back({"cubic_bspline", "", {q(1, 8), q(4, 8), q(6, 8), q(4, 8), q(1, 8)}, 3});
    s.push_back({"dual_three_point", "1/32",
                 {-3 * w3, q(1, 4) - 3 * w3, q(3, 4) + 6 * w3, q(3, 4) + 6 * w3, q(1, 4) - 3 * w3, -3 * w3}, 3});
    s.push_back({"four_point", "1/16", {-w4, q(0), q(1, 2) + w4, q(1), q(1, 2) + w4, q(0), -w4}, 3});
    s.push_back({"dual_c2_four_point", "1/128",
                 {-5 * wc, -7 * wc, q(1, 4) + 3 * wc, q(3, 4) + 9 * wc, q(3, 4) + 9 * wc, q(1, 4) + 3 * wc, -7 * wc,
                  -5 * wc},
                 3});
    s.push_back({"six_point", "1/96",
                 {w6, q(0), q(-1, 16) - 3 * w6, q(0), q(9, 16) + 2 * w6, q(1), q(9, 16) + 2 * w6, q(0),
                  q(-1, 16) - 3 * w6, q(0), w6},
                 2});
    for (auto& scheme : s)
        for (auto& a : scheme.mask) a.canonicalize();
    return s;
}

std::optional<std::vector<mpq_class>> parse_mask(const std::string& text) {
    std::vector<mpq_class> mask;
    if (text.empty()) return mask;  // empty: mask_problem says so
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto first = item.find_first_not_of(" \t");
        const auto last = item.find_last_not_of(" \t");
        if (first == std::string::npos) return std::nullopt;
        item = item.substr(first, last - first + 1);
        mpq_class value;
        if (item.find_first_not_of("+-0123456789/") != std::string::npos || value.set_str(item, 10) != 0)
            return std::nullopt;
        if (value.get_den() == 0) return std::nullopt;
        value.canonicalize();
        mask.push_back(value);
    }
    return mask;
}

std::string mask_problem(const std::vector<mpq_class>& mask) {
    if (mask.empty()) return "the mask is empty";
    if (mask.size() < 3) return "the mask has fewer than 3 weights, so a facet would depend on fewer than 2 points";
    mpq_class even = 0, odd = 0;
    for (std::size_t j = 0; j < mask.size(); ++j) (j % 2 == 0 ? even : odd) += mask[j];
    if (even + odd != 2) return "the weights sum to " + mpq_class(even + odd).get_str() + ", not 2";
    if (even != 1 || odd != 1)
        return "the even weights sum to " + even.get_str() + " and the odd ones to " + odd.get_str() +
               ", not 1 each, so the scheme does not reproduce constants";
    for (std::size_t j = 0; j < mask.size(); ++j)
        if (mask[j] != mask[mask.size() - 1 - j])
            return "the mask is not symmetric (a_" + std::to_string(j) + " != a_" +
                   std::to_string(mask.size() - 1 - j) + "), and the solver relies on that symmetry";
    if (mask.front() == 0) return "the mask starts with a zero weight; drop the zeros at both ends";
    return "";
}

}  // namespace generator
