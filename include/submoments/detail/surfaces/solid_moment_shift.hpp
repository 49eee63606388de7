// SPDX-License-Identifier: MIT
#pragma once
// Raw solid moments about the origin from those about a reference point r, and the volume's
// tolerance, shared by the surface and polyhedron functions.

#include <array>
#include <limits>

#include "../numeric/moment_index.hpp"
#include "../numeric/moment_shift.hpp"
#include "surface_number.hpp"

namespace submoments::detail {

/// With x = x' + r_x, ...: M_{p,q,s} = sum C(p,a) C(q,b) C(s,c) r_x^(p-a) r_y^(q-b) r_z^(s-c) M'_{a,b,c}.
template <int D, class C>
void shift_solid_moments(const C (&local)[solid_moment_count(D)], const std::array<C, 3>& r,
                         C (&out)[solid_moment_count(D)]) {
    for (int p = 0; p <= D; ++p)
        for (int q = 0; p + q <= D; ++q)
            for (int s = 0; p + q + s <= D; ++s) {
                C sum = 0;
                for (int a = p; a >= 0; --a)
                    for (int b = q; b >= 0; --b)
                        for (int c = s; c >= 0; --c) {
                            C w = C(binomial(p, a) * binomial(q, b) * binomial(s, c));
                            for (int k = a; k < p; ++k) w *= r[0];
                            for (int k = b; k < q; ++k) w *= r[1];
                            for (int k = c; k < s; ++k) w *= r[2];
                            sum += w * local[solid_moment_index(a, b, c)];
                        }
                out[solid_moment_index(p, q, s)] = sum;
            }
}

/// A volume at or below this is zero: `bound` times eps of double (0 when exact), `magnitude`
/// the sum of the magnitudes of the volume's terms.
template <class C>
C volume_tolerance(const C& magnitude, double bound = 64) {
    if constexpr (surface_number<C>::exact) {
        (void)bound;
        return C(0);
    } else {
        return bound * std::numeric_limits<double>::epsilon() * magnitude;
    }
}

}  // namespace submoments::detail
