// SPDX-License-Identifier: MIT
#pragma once
// Reporting a region with positive area whatever the orientation of its curve, as
// mass_properties, shape_moments and extruded_mass_properties do: a clockwise simple curve reads
// as its counter-clockwise reversal. The raw moments and central_moments stay signed.

#include <cstddef>

#include "evaluate.hpp"
#include "local_centroid.hpp"

namespace submoments::detail {

/// True when the signed area is negative (a clockwise simple curve).
template <class C, int D>
bool negative_area(const local_moments<C, D>& local) {
    return local(0, 0) < 0;
}

/// Negates every value when `negate` holds; moments of any degree change sign together with the
/// area when the curve is reversed.
template <class C, std::size_t N>
void negate_all_if(bool negate, C (&values)[N]) {
    if (!negate) return;
    for (C& v : values) v = -v;
}

/// The area and the central second moments of the region, positive for a simple curve.
template <class C>
struct positive_second_moments {
    C area;
    C mu20;
    C mu11;
    C mu02;
};

/// Straight from the local frame (no shift to the origin and back): with the centroid c' in that
/// frame, mu20 = M'_{2,0} - c'_x M'_{1,0}, and so on.
template <class T, class C, int D>
positive_second_moments<C> second_moments_about(const local_moments<C, D>& local,
                                                const local_centroid_result<T, C>& c) {
    static_assert(D >= 2, "submoments: the second moments need the tables of degree 2");
    C v[] = {local(0, 0), local(2, 0) - c.x * local(1, 0), local(1, 1) - c.x * local(0, 1),
             local(0, 2) - c.y * local(0, 1)};
    negate_all_if(negative_area(local), v);
    return {v[0], v[1], v[2], v[3]};
}

}  // namespace submoments::detail
