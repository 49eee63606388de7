// SPDX-License-Identifier: MIT
#pragma once
// What both translation units evaluate: the same templates, instantiated in each (one scheme in
// both, the others in one or the other), so the linker must merge identical definitions.

#include <submoments/rational.hpp>
#include <submoments/submoments.hpp>

#include <array>
#include <string>
#include <vector>

struct unit_result {
    std::string scheme;
    mpq_class exact_area;  // mpq_class path
    double area = 0;       // double path, mass_properties
    double mu20 = 0;       // double path, central_moments
    mpq_class exact_mu20;  // mpq_class path, central_moments
};

std::vector<unit_result> evaluate_in_first();
std::vector<unit_result> evaluate_in_second();

template <class Scheme>
unit_result evaluate_whale() {
    const std::vector<std::array<double, 2>> whale = {{0, 0}, {2, 0}, {2, 1}, {1.0 / 3, 0.25}, {0, 1}};
    const std::vector<std::array<mpq_class, 2>> exact = {
        {0, 0}, {2, 0}, {2, 1}, {mpq_class(1, 3), mpq_class(1, 4)}, {0, 1}};
    unit_result r;
    r.scheme = std::string(Scheme::name);
    const auto a = submoments::area(Scheme{}, exact);
    const auto m = submoments::mass_properties(Scheme{}, whale);
    const auto c = submoments::central_moments<2>(Scheme{}, whale);
    const auto e = submoments::central_moments<2>(Scheme{}, exact);
    r.exact_area = a ? *a : mpq_class(-1);
    r.area = m ? m->mass : -1;
    r.mu20 = c ? (*c)(2, 0) : -1;
    r.exact_mu20 = e ? (*e)(2, 0) : mpq_class(-1);
    return r;
}
