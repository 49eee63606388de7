// SPDX-License-Identifier: MIT
#pragma once
// The moments of regular patches in double, by the divergence theorem: with the field
// F = (x^{p+1} y^q z^r / (p + 1), 0, 0), whose divergence is x^p y^q z^r,
//   M_{p,q,r} = sum over patches of 1/(p+1) int x^{p+1} y^q z^r (y_u z_v - y_v z_u) du dv,
// which the rules of patch_rules.hpp integrate exactly (up to rounding). The patches come in
// chunks of up to 64, coordinates relative to the reference point, as structures of arrays; a
// block of one vector of patches runs at a time, each patch its own lane, so nothing is
// reassociated. Tensor patches use sum factorisation (the net contracted along v, then along
// u). Compiled for the baseline, AVX2+FMA and AVX-512 and chosen at run time (dispatch.hpp).

#include <cstddef>

#include "../kernels/dispatch.hpp"
#include "../kernels/simd.hpp"
#include "../numeric/moment_index.hpp"
#include "patch_rules.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

inline constexpr int patch_chunk_capacity = 64;

/// Up to 64 patches of `points` control points each: data[axis][point][patch].
template <int points>
struct patch_chunk {
    double data[3][points][patch_chunk_capacity];
    int count = 0;
};

/// What a chunk adds: the moments, without their 1/(p+1), in the order of solid_moment_index,
/// and the sum of the patches' |volume| (with the x field; the scale of the volume's rounding
/// error: a patch's quadrature sums a few dozen terms of about its size).
struct patch_chunk_result {
    double moment[solid_moment_count(2)] = {};
    double magnitude = 0;
};

/// Adds one node's terms: a = w x n_x, and x, y, z there.
template <int D, class V>
SUBMOMENTS_KERNEL_INLINE void add_node(const V& a, const V& x, const V& y, const V& z,
                                       V (&sums)[solid_moment_count(2)]) {
    sums[0] += a;
    if constexpr (D >= 1) {
        const V ax = a * x;
        const V ay = a * y;
        const V az = a * z;
        sums[1] += ax;
        sums[2] += ay;
        sums[3] += az;
        if constexpr (D >= 2) {
            sums[4] += ax * x;
            sums[5] += ax * y;
            sums[6] += ax * z;
            sums[7] += ay * y;
            sums[8] += ay * z;
            sums[9] += az * z;
        }
    }
}

/// One block of tensor patches (B-spline order 3 or 4) starting at lane `first` of the chunk.
/// The basis sums to 1 and its derivative to 0, so a contraction takes order - 1 products of
/// differences to the last point: sum_j b_j P_j = P_last + sum_{j<last} b_j (P_j - P_last). The
/// weights are folded into the derivative bases (w_a in u, w_b in v): every term of
/// y_u z_v - y_v z_u has one derivative in each direction, so it comes out times w_a w_b.
template <int order, int D, class V>
SUBMOMENTS_KERNEL_INLINE void tensor_block(const patch_chunk<order * order>& chunk, int first,
                                           V (&sums)[solid_moment_count(2)], V& magnitude) {
    constexpr int G = tensor_nodes(order, D);
    constexpr int L = order - 1;  // the last control point of a row or column
    const auto& rule = tensor_rule<order, G>::get();
    // Along v, column i: t[i][b] = sum_j P_ij b_j(v_b) for x, y, z, and w_b sum_j P_ij b_j'(v_b)
    // for y and z; stored as differences to column L for the pass along u.
    V tx[order][G], ty[order][G], tz[order][G], tyv[order][G], tzv[order][G];
    for (int i = 0; i < order; ++i) {
        V dx[L], dy[L], dz[L];
        V lx, ly, lz;
        load(lx, &chunk.data[0][i + order * L][first]);
        load(ly, &chunk.data[1][i + order * L][first]);
        load(lz, &chunk.data[2][i + order * L][first]);
        for (int j = 0; j < L; ++j) {
            V px, py, pz;
            load(px, &chunk.data[0][i + order * j][first]);
            load(py, &chunk.data[1][i + order * j][first]);
            load(pz, &chunk.data[2][i + order * j][first]);
            dx[j] = px - lx;
            dy[j] = py - ly;
            dz[j] = pz - lz;
        }
        for (int b = 0; b < G; ++b) {
            const double* bv = rule.b[b];
            const double* dv = rule.wdb[b];
            V sx = lx + bv[0] * dx[0], sy = ly + bv[0] * dy[0], sz = lz + bv[0] * dz[0];
            V vy = dv[0] * dy[0], vz = dv[0] * dz[0];
            for (int j = 1; j < L; ++j) {
                sx += bv[j] * dx[j];
                sy += bv[j] * dy[j];
                sz += bv[j] * dz[j];
                vy += dv[j] * dy[j];
                vz += dv[j] * dz[j];
            }
            tx[i][b] = sx;
            ty[i][b] = sy;
            tz[i][b] = sz;
            tyv[i][b] = vy;
            tzv[i][b] = vz;
        }
    }
    for (int i = 0; i < L; ++i)
        for (int b = 0; b < G; ++b) {
            tx[i][b] -= tx[L][b];
            ty[i][b] -= ty[L][b];
            tz[i][b] -= tz[L][b];
            tyv[i][b] -= tyv[L][b];
            tzv[i][b] -= tzv[L][b];
        }
    // Along u, node by node: first the nodes' x n_x w, x, y, z, then their sums, so that neither
    // loop needs more registers than AVX2 has (the ten sums and the seven fields together
    // would spill). Each lane is one patch, so the volume's sum ends as the lanes' patch
    // volumes, whose magnitudes are the rounding scale.
    V node_a[G * G], node_x[G * G], node_y[G * G], node_z[G * G];
    for (int a = 0; a < G; ++a) {
        const double* bu = rule.b[a];
        const double* du = rule.wdb[a];
        for (int b = 0; b < G; ++b) {
            V yu = du[0] * ty[0][b];
            V zv = tzv[L][b] + bu[0] * tzv[0][b];
            V yv = tyv[L][b] + bu[0] * tyv[0][b];
            V zu = du[0] * tz[0][b];
            V x = tx[L][b] + bu[0] * tx[0][b];
            for (int i = 1; i < L; ++i) {
                yu += du[i] * ty[i][b];
                zv += bu[i] * tzv[i][b];
                yv += bu[i] * tyv[i][b];
                zu += du[i] * tz[i][b];
                x += bu[i] * tx[i][b];
            }
            node_a[a * G + b] = (yu * zv - yv * zu) * x;
            node_x[a * G + b] = x;
            V y = ty[L][b] + bu[0] * ty[0][b];
            V z = tz[L][b] + bu[0] * tz[0][b];
            for (int i = 1; i < L; ++i) {
                y += bu[i] * ty[i][b];
                z += bu[i] * tz[i][b];
            }
            node_y[a * G + b] = y;
            node_z[a * G + b] = z;
        }
    }
    V acc[solid_moment_count(2)];
    for (auto& v : acc) v = V{} + 0.0;
    for (int k = 0; k < G * G; ++k) add_node<D>(node_a[k], node_x[k], node_y[k], node_z[k], acc);
    for (int k = 0; k < solid_moment_count(2); ++k) sums[k] += acc[k];
    V size;
    absolute(size, acc[0]);
    magnitude += size;
}

/// One block of Loop patches.
template <int D, class V>
SUBMOMENTS_KERNEL_INLINE void triangle_block(const patch_chunk<loop_basis::points>& chunk, int first,
                                             V (&sums)[solid_moment_count(2)], V& magnitude) {
    constexpr int G = triangle_nodes(D);
    constexpr int P = loop_basis::points;
    const auto& rule = triangle_rule<G>::get();
    V acc[solid_moment_count(2)];
    for (auto& v : acc) v = V{} + 0.0;
    V px[P], py[P], pz[P];
    for (int k = 0; k < P; ++k) {
        load(px[k], &chunk.data[0][k][first]);
        load(py[k], &chunk.data[1][k][first]);
        load(pz[k], &chunk.data[2][k][first]);
    }
    for (int n = 0; n < triangle_rule<G>::nodes; ++n) {
        V x = rule.b[n][0] * px[0], y = rule.b[n][0] * py[0], z = rule.b[n][0] * pz[0];
        V yu = rule.bu[n][0] * py[0], zu = rule.bu[n][0] * pz[0];
        V yv = rule.bv[n][0] * py[0], zv = rule.bv[n][0] * pz[0];
        for (int k = 1; k < P; ++k) {
            x += rule.b[n][k] * px[k];
            y += rule.b[n][k] * py[k];
            z += rule.b[n][k] * pz[k];
            yu += rule.bu[n][k] * py[k];
            zu += rule.bu[n][k] * pz[k];
            yv += rule.bv[n][k] * py[k];
            zv += rule.bv[n][k] * pz[k];
        }
        const V a = rule.w[n] * (yu * zv - yv * zu) * x;
        add_node<D>(a, x, y, z, acc);
    }
    for (int k = 0; k < solid_moment_count(2); ++k) sums[k] += acc[k];
    V size;
    absolute(size, acc[0]);
    magnitude += size;
}

/// The patch shapes: which block function a chunk of `points` control points takes.
enum class patch_shape { bicubic, biquadratic, loop_triangle };

template <patch_shape S>
inline constexpr int patch_points = S == patch_shape::bicubic ? 16 : S == patch_shape::biquadratic ? 9 : 12;

/// All blocks of a chunk (zero-padded to whole vectors: a patch at the origin adds nothing),
/// lanes summed in a fixed order.
template <patch_shape S, int D, class V>
SUBMOMENTS_KERNEL_INLINE void run_patch_chunk(const patch_chunk<patch_points<S>>& chunk, patch_chunk_result& r) {
    constexpr int W = lanes_of<V>;
    V sums[solid_moment_count(2)];
    V magnitude;
    for (auto& s : sums) s = V{} + 0.0;
    magnitude = V{} + 0.0;
    for (int first = 0; first < chunk.count; first += W) {
        if constexpr (S == patch_shape::bicubic) tensor_block<4, D>(chunk, first, sums, magnitude);
        else if constexpr (S == patch_shape::biquadratic) tensor_block<3, D>(chunk, first, sums, magnitude);
        else triangle_block<D>(chunk, first, sums, magnitude);
    }
    alignas(64) double lanes[W];
    for (int mu = 0; mu < solid_moment_count(D); ++mu) {
        store(sums[mu], lanes);
        double s = 0;
        for (int l = 0; l < W; ++l) s += lanes[l];
        r.moment[mu] = s;
    }
    store(magnitude, lanes);
    double m = 0;
    for (int l = 0; l < W; ++l) m += lanes[l];
    r.magnitude = m;
}

#if SUBMOMENTS_VECTOR_EXTENSION
using patch_baseline_vector = vec2d;
#else
using patch_baseline_vector = double;
#endif

template <patch_shape S, int D>
[[gnu::noinline]] void patch_chunk_baseline(const patch_chunk<patch_points<S>>& chunk, patch_chunk_result& r) {
    run_patch_chunk<S, D, patch_baseline_vector>(chunk, r);
}

#if SUBMOMENTS_X86_DISPATCH
template <patch_shape S, int D>
[[gnu::target("avx2,fma"), gnu::noinline]] void patch_chunk_avx2(const patch_chunk<patch_points<S>>& chunk,
                                                                 patch_chunk_result& r) {
    run_patch_chunk<S, D, vec4d>(chunk, r);
}

template <patch_shape S, int D>
[[gnu::target("avx512f,avx512dq,avx2,fma"), gnu::noinline]] void patch_chunk_avx512(
    const patch_chunk<patch_points<S>>& chunk, patch_chunk_result& r) {
    run_patch_chunk<S, D, vec8d>(chunk, r);
}
#endif

/// The chunk's moments with the widest kernel the CPU has. Lanes past chunk.count must be zero.
template <patch_shape S, int D>
void patch_chunk_moments(const patch_chunk<patch_points<S>>& chunk, patch_chunk_result& r) {
#if SUBMOMENTS_X86_DISPATCH
    const isa level = detected_isa();
    if (level == isa::avx512) return patch_chunk_avx512<S, D>(chunk, r);
    if (level == isa::avx2) return patch_chunk_avx2<S, D>(chunk, r);
#endif
    patch_chunk_baseline<S, D>(chunk, r);
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
