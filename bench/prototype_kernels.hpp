#pragma once
// Prototype contraction kernels, measured against the library's (bench/prototypes.cpp).
// Not part of the library: these are candidates for detail/contract.hpp.
//
// All kernels share one frame: the closed curve is copied chunk by chunk into separate x and y
// arrays relative to its first point (the wrap-around unrolled), and L consecutive facets are
// evaluated side by side in "lanes": lane j handles facet f + j and has its own accumulators,
// so the compiler vectorises across facets without reassociating any sum (no fast-math).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "scheme_tables.hpp"

namespace submoments_bench::proto {

constexpr int moment_count(int d) { return (d + 1) * (d + 2) / 2; }
using table::moment_index;

constexpr int chunk = 256;  // facets per copied chunk

/// Raw moments about (ref_x, ref_y).
template <class C, int D>
struct local_moments {
    C ref_x = 0, ref_y = 0;
    C m[moment_count(D)] = {};
};

/// Calls body(x, y, count) for consecutive chunks of facets; x and y hold count + m - 1
/// coordinates relative to (rx, ry), so facet f of the chunk reads x[f .. f + m).
template <int m, class C, class T, class Body>
void for_each_chunk(const std::array<T, 2>* points, std::size_t n, C rx, C ry, Body&& body) {
    alignas(64) C x[chunk + m - 1];
    alignas(64) C y[chunk + m - 1];
    for (std::size_t start = 0; start < n; start += chunk) {
        const int count = static_cast<int>(std::min<std::size_t>(chunk, n - start));
        const int size = count + m - 1;
        if (start + size <= n) {  // no wrap-around: a plain loop the compiler vectorises
            const std::array<T, 2>* from = points + start;
            for (int j = 0; j < size; ++j) {
                x[j] = C(from[j][0]) - rx;
                y[j] = C(from[j][1]) - ry;
            }
        } else {
            std::size_t i = start;
            for (int j = 0; j < size; ++j) {
                x[j] = C(points[i][0]) - rx;
                y[j] = C(points[i][1]) - ry;
                if (++i == n) i = 0;
            }
        }
        body(x, y, count);
    }
}

/// Running totals of the chunk sums, with a compensation term (Knuth's two-sum): the lanes
/// only ever sum one chunk, so the rounding error does not grow with n.
template <class C, int N>
struct totals {
    C sum[N] = {}, compensation[N] = {};
    void add(int i, C v) {
        const C s = sum[i] + v, part = s - sum[i];
        compensation[i] += (sum[i] - (s - part)) + (v - part);
        sum[i] = s;
    }
    C value(int i) const { return sum[i] + compensation[i]; }
};

/// Sum of the lanes of each accumulator, in a fixed pairwise order.
template <int L, class C>
C sum_lanes(const C (&a)[L]) {
    C v[L];
    for (int j = 0; j < L; ++j) v[j] = a[j];
    for (int width = L / 2; width >= 1; width /= 2)
        for (int j = 0; j < width; ++j) v[j] += v[j + width];
    return v[0];
}

// ---------------------------------------------------------------------------------------------
// Kernel "gauss": the polynomial B-spline schemes (m = 2, 3, 4). A facet is a polynomial piece
// of degree m - 1; by Green's theorem M_{p,q} = 1/(p+1) sum_facets ∫_0^1 x^{p+1} y^q y' dt, a
// polynomial of degree (d+1)(m-1) + m-2, integrated exactly by Gauss-Legendre with G nodes.

constexpr int gauss_nodes(int m, int D) { return ((D + 1) * (m - 1) + m - 2) / 2 + 1; }

/// The uniform B-spline basis of order m (degree m-1) on one facet at the G Gauss nodes.
template <int m, int G>
struct gauss_rule {
    double b[G][m], db[G][m], w[G];

    static const gauss_rule& get() {
        static const gauss_rule rule = make();
        return rule;
    }

private:
    // Cardinal B-spline of order k on [0, k] and its derivative.
    static long double spline(int k, long double s) {
        if (k == 1) return s >= 0 && s < 1 ? 1.0L : 0.0L;
        return (s * spline(k - 1, s) + (k - s) * spline(k - 1, s - 1)) / (k - 1);
    }
    static long double spline_derivative(int k, long double s) { return spline(k - 1, s) - spline(k - 1, s - 1); }

    static gauss_rule make() {
        gauss_rule r{};
        const long double pi = 3.141592653589793238462643383279502884L;
        for (int g = 0; g < G; ++g) {
            // Newton on the Legendre polynomial P_G, from the usual cosine guess.
            long double z = std::cos(pi * (g + 0.75L) / (G + 0.5L)), dp = 0;
            for (int it = 0; it < 100; ++it) {
                long double p0 = 1, p1 = z;
                for (int k = 2; k <= G; ++k) {
                    const long double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                if (G == 1) { p1 = z; p0 = 1; }
                dp = G * (z * p1 - p0) / (z * z - 1);
                const long double step = p1 / dp;
                z -= step;
                if (std::fabs(step) < 1e-19L) break;
            }
            const long double t = (1 - z) / 2;  // node on [0, 1]
            r.w[g] = static_cast<double>(1 / ((1 - z * z) * dp * dp));  // 2/((1-z^2)P'^2) halved
            for (int i = 0; i < m; ++i) {
                r.b[g][i] = static_cast<double>(spline(m, t + m - 1 - i));
                r.db[g][i] = static_cast<double>(spline_derivative(m, t + m - 1 - i));
            }
        }
        return r;
    }
};

/// Accumulates S_{p,q} = sum w X^{p+1} Y^q Y' over the nodes, for L facets starting at x, y.
/// The accumulators are locals of the caller's loop (no aliasing with x, y), one per lane.
template <int m, int D, int L, class C>
inline void gauss_facets(const C* x, const C* y, const gauss_rule<m, gauss_nodes(m, D)>& rule,
                         C (&acc)[moment_count(D)][L]) {
    constexpr int G = gauss_nodes(m, D);
    // Every statement is a loop over the lanes, innermost: that is what the vectoriser needs.
    for (int g = 0; g < G; ++g) {
        C X[L] = {}, Y[L] = {}, V[L] = {};
        for (int i = 0; i < m; ++i) {
            const C b = C(rule.b[g][i]), db = C(rule.db[g][i]);
            for (int j = 0; j < L; ++j) X[j] += b * x[j + i];
            for (int j = 0; j < L; ++j) Y[j] += b * y[j + i];
            for (int j = 0; j < L; ++j) V[j] += db * y[j + i];
        }
        C xp[L];  // w X^{p+1} Y'
        for (int j = 0; j < L; ++j) xp[j] = C(rule.w[g]) * V[j] * X[j];
        for (int p = 0; p <= D; ++p) {
            C term[L];
            for (int j = 0; j < L; ++j) term[j] = xp[j];
            for (int q = 0; p + q <= D; ++q) {
                for (int j = 0; j < L; ++j) acc[moment_index(p, q)][j] += term[j];
                for (int j = 0; j < L; ++j) term[j] *= Y[j];
            }
            for (int j = 0; j < L; ++j) xp[j] *= X[j];
        }
    }
}

/// One chunk: full groups of L facets, then the rest one by one; its sums go into `total`.
template <int m, int D, int L, class C>
void gauss_chunk(const C* x, const C* y, int count, totals<C, moment_count(D)>& total) {
    const auto& rule = gauss_rule<m, gauss_nodes(m, D)>::get();
    C lanes[moment_count(D)][L] = {};
    C single[moment_count(D)][1] = {};
    int f = 0;
    for (; f + L <= count; f += L) gauss_facets<m, D, L>(x + f, y + f, rule, lanes);
    for (; f < count; ++f) gauss_facets<m, D, 1>(x + f, y + f, rule, single);
    for (int mu = 0; mu < moment_count(D); ++mu) total.add(mu, sum_lanes<L>(lanes[mu]) + single[mu][0]);
}

template <int m, int D, int L, class T>
local_moments<double, D> gauss(const std::vector<std::array<T, 2>>& points) {
    using C = double;
    local_moments<C, D> r;
    r.ref_x = points[0][0];
    r.ref_y = points[0][1];
    totals<C, moment_count(D)> total;
    for_each_chunk<m>(points.data(), points.size(), r.ref_x, r.ref_y,
                      [&](const C* x, const C* y, int count) { gauss_chunk<m, D, L>(x, y, count, total); });
    for (int p = 0; p <= D; ++p)
        for (int q = 0; p + q <= D; ++q) {
            const int mu = moment_index(p, q);
            r.m[mu] = total.value(mu) / (p + 1);
        }
    return r;
}

// ---------------------------------------------------------------------------------------------
// Kernel "grouped": any scheme, from its table. Every term is anchor * prefix * leaf, where the
// anchor is the factor at offset 0 (x if the term has one, else y), the leaf its last factor
// and the prefix the rest. Terms that share anchor and prefix form a group, evaluated as
//   acc[mu] += (anchor * prefix) * (sum_leaves c * leaf):
// one multiply-add per term, plus a few multiplies per group.

struct factor {
    std::uint8_t var;  // 0 = x, 1 = y
    std::uint8_t offset;
};

struct group {
    int mu;
    int prefix_size;
    factor prefix[6];  // anchor first
    std::uint8_t leaf_var;
    int leaf_begin, leaf_end;  // into program::leaf_offset / leaf_coefficient
};

struct program {
    std::vector<group> groups;
    std::vector<std::uint8_t> leaf_offset;
    std::vector<double> leaf_coefficient;
};

template <class Table, int D>
const program& grouped_program() {
    static const program prog = [] {
        program pr;
        for (int d = 0; d <= D; ++d)
            for (int q = 0; q <= d; ++q) {
                const int p = d - q, mu = moment_index(p, q), width = d + 2;
                std::map<std::vector<int>, std::vector<std::pair<int, double>>> groups;  // key: mu, leaf var, prefix
                for (std::uint32_t t = Table::term_begin[mu]; t < Table::term_begin[mu + 1]; ++t) {
                    std::vector<factor> f;
                    for (int i = 0; i < width; ++i)
                        f.push_back({std::uint8_t(i <= p ? 0 : 1), Table::term_offsets[t][i]});
                    // The anchor: the first factor at offset 0 (x factors come first).
                    const auto anchor = std::find_if(f.begin(), f.end(), [](factor v) { return v.offset == 0; });
                    std::vector<factor> rest(f.begin(), anchor);
                    rest.insert(rest.end(), anchor + 1, f.end());
                    const factor leaf = rest.back();
                    rest.pop_back();
                    std::vector<int> key = {anchor->var, leaf.var};
                    for (factor v : rest) key.push_back(v.var * 64 + v.offset);
                    groups[key].push_back({leaf.offset, Table::term_coefficients[t]});
                }
                for (const auto& [key, leaves] : groups) {
                    group g{};
                    g.mu = mu;
                    g.prefix[0] = {std::uint8_t(key[0]), 0};
                    g.prefix_size = 1;
                    for (std::size_t i = 2; i < key.size(); ++i)
                        g.prefix[g.prefix_size++] = {std::uint8_t(key[i] / 64), std::uint8_t(key[i] % 64)};
                    g.leaf_var = std::uint8_t(key[1]);
                    g.leaf_begin = static_cast<int>(pr.leaf_offset.size());
                    for (const auto& [offset, c] : leaves) {
                        pr.leaf_offset.push_back(std::uint8_t(offset));
                        pr.leaf_coefficient.push_back(c);
                    }
                    g.leaf_end = static_cast<int>(pr.leaf_offset.size());
                    pr.groups.push_back(g);
                }
            }
        return pr;
    }();
    return prog;
}

template <int D, int L, class C>
inline void grouped_facets(const C* x, const C* y, const program& pr, C (&acc)[moment_count(D)][L]) {
    const C* coordinate[2] = {x, y};
    for (const group& g : pr.groups) {
        C prefix[L], sum[L] = {};
        const C* a = coordinate[g.prefix[0].var];
        for (int j = 0; j < L; ++j) prefix[j] = a[j];
        for (int i = 1; i < g.prefix_size; ++i) {
            const C* v = coordinate[g.prefix[i].var] + g.prefix[i].offset;
            for (int j = 0; j < L; ++j) prefix[j] *= v[j];
        }
        const C* leaf = coordinate[g.leaf_var];
        for (int t = g.leaf_begin; t < g.leaf_end; ++t) {
            const C c = C(pr.leaf_coefficient[t]);
            const C* v = leaf + pr.leaf_offset[t];
            for (int j = 0; j < L; ++j) sum[j] += c * v[j];
        }
        for (int j = 0; j < L; ++j) acc[g.mu][j] += prefix[j] * sum[j];
    }
}

template <class Table, int D, int L, class T>
local_moments<double, D> grouped(const std::vector<std::array<T, 2>>& points) {
    using C = double;
    local_moments<C, D> r;
    const program& pr = grouped_program<Table, D>();
    r.ref_x = points[0][0];
    r.ref_y = points[0][1];
    totals<C, moment_count(D)> total;
    for_each_chunk<Table::support>(points.data(), points.size(), r.ref_x, r.ref_y,
                                   [&](const C* x, const C* y, int count) {
                                       C lanes[moment_count(D)][L] = {};
                                       C single[moment_count(D)][1] = {};
                                       int f = 0;
                                       for (; f + L <= count; f += L) grouped_facets<D, L>(x + f, y + f, pr, lanes);
                                       for (; f < count; ++f) grouped_facets<D, 1>(x + f, y + f, pr, single);
                                       for (int mu = 0; mu < moment_count(D); ++mu)
                                           total.add(mu, sum_lanes<L>(lanes[mu]) + single[mu][0]);
                                   });
    for (int mu = 0; mu < moment_count(D); ++mu) r.m[mu] = total.value(mu);
    return r;
}

// ---------------------------------------------------------------------------------------------
// Kernel "unrolled": the table turned into straight-line code at compile time, one facet at a
// time, inside a loop over L lanes that the loop vectoriser turns into vector code. Groups are
// the runs of consecutive terms that share all offsets but the last (the table is sorted): each
// term is one multiply-add into the group's sum, each group one multiply-add into its moment.
// Offsets and coefficients are constants, so a coordinate is loaded once per facet and shared
// by every term that reads it, and common prefix products are shared by value numbering.

template <class Table, int D>
struct unrolled_layout {
    static constexpr std::size_t terms = Table::term_begin[moment_count(D)];
    static constexpr int moment_of(std::size_t t) {
        int mu = 0;
        while (Table::term_begin[mu + 1] <= t) ++mu;
        return mu;
    }
    static constexpr int degree_of(int mu) {
        int d = 0;
        while (moment_count(d) <= mu) ++d;
        return d;
    }
    static constexpr int x_factors(int mu) {
        const int d = degree_of(mu);
        return d - (d == 0 ? mu : mu - moment_count(d - 1)) + 1;
    }
    /// The factor a group sums over: the last one (a y), except for terms x...x * y_0 without
    /// an x at offset 0, where it is the last x (else each of those would be a group of its own).
    static constexpr int leaf(std::size_t t) {
        const int mu = moment_of(t), width = degree_of(mu) + 2, xs = x_factors(mu);
        const auto& o = Table::term_offsets[t];
        return xs == width - 1 && o[width - 1] == 0 && o[0] != 0 ? xs - 1 : width - 1;
    }
    static constexpr bool same_prefix(std::size_t a, std::size_t b) {
        const int mu = moment_of(a);
        if (moment_of(b) != mu || leaf(a) != leaf(b)) return false;
        const int width = degree_of(mu) + 2;
        for (int i = 0; i < width; ++i)
            if (i != leaf(a) && Table::term_offsets[a][i] != Table::term_offsets[b][i]) return false;
        return true;
    }
    /// last[t]: t is the last term of its group.
    static constexpr std::array<bool, terms> last = [] {
        std::array<bool, terms> r{};
        for (std::size_t t = 0; t < terms; ++t) r[t] = t + 1 == terms || !same_prefix(t, t + 1);
        return r;
    }();
    /// The groups of a moment take turns in `partials` accumulators: independent chains of
    /// multiply-adds instead of one long dependent one.
    static constexpr int partials = 4;  // the sums below are written for 4
    static constexpr std::array<int, terms> slot = [] {
        std::array<int, terms> r{};
        int group = 0;
        for (std::size_t t = 0; t < terms; ++t) {
            if (t > 0 && moment_of(t) != moment_of(t - 1)) group = 0;
            r[t] = group % partials;
            if (last[t]) ++group;
        }
        return r;
    }();
};

template <class Table, int D, std::size_t t, class C>
[[gnu::always_inline]] inline void unrolled_term(const C* x, const C* y, C* acc, C& sum) {
    using layout = unrolled_layout<Table, D>;
    constexpr int mu = layout::moment_of(t);
    constexpr int width = layout::degree_of(mu) + 2;
    constexpr int xs = layout::x_factors(mu);
    constexpr int leaf = layout::leaf(t);
    constexpr C c = C(Table::term_coefficients[t]);
    const auto factor = [&](int i) { return (i < xs ? x : y)[Table::term_offsets[t][i]]; };
    sum += c * factor(leaf);
    if constexpr (layout::last[t]) {
        C prefix = factor(leaf == 0 ? 1 : 0);
        for (int i = leaf == 0 ? 2 : 1; i < width; ++i)
            if (i != leaf) prefix *= factor(i);
        acc[mu * layout::partials + layout::slot[t]] += prefix * sum;
        sum = 0;
    }
}

/// All terms for one facet (x, y point at its window); acc[mu] accumulates.
template <class Table, int D, class C, std::size_t... t>
[[gnu::always_inline]] inline void unrolled_facet(const C* x, const C* y, C* acc, std::index_sequence<t...>) {
    C sum = 0;
    (unrolled_term<Table, D, t>(x, y, acc, sum), ...);
}

/// Each facet of a chunk writes its own contributions (no reduction inside the loop, so the
/// loop vectoriser takes it as it is); L lanes then sum them.
template <class Table, int D, int L, class T>
local_moments<double, D> unrolled(const std::vector<std::array<T, 2>>& points) {
    using C = double;
    constexpr int count_mu = moment_count(D);
    constexpr auto all = std::make_index_sequence<unrolled_layout<Table, D>::terms>{};
    local_moments<C, D> r;
    r.ref_x = points[0][0];
    r.ref_y = points[0][1];
    totals<C, count_mu> total;
    for_each_chunk<Table::support>(points.data(), points.size(), r.ref_x, r.ref_y,
                                   [&](const C* x, const C* y, int count) {
                                       alignas(64) C contribution[count_mu][chunk + L];
                                       constexpr int k = unrolled_layout<Table, D>::partials;
                                       for (int f = 0; f < count; ++f) {
                                           C a[count_mu * k] = {};
                                           unrolled_facet<Table, D>(x + f, y + f, a, all);
                                           for (int mu = 0; mu < count_mu; ++mu)
                                               contribution[mu][f] = (a[mu * k] + a[mu * k + 1]) + (a[mu * k + 2] + a[mu * k + 3]);
                                       }
                                       for (int mu = 0; mu < count_mu; ++mu) {
                                           for (int f = count; f % L != 0; ++f) contribution[mu][f] = 0;
                                           C v[L] = {};
                                           for (int f = 0; f < count; f += L)
                                               for (int j = 0; j < L; ++j) v[j] += contribution[mu][f + j];
                                           total.add(mu, sum_lanes<L>(v));
                                       }
                                   });
    for (int mu = 0; mu < count_mu; ++mu) r.m[mu] = total.value(mu);
    return r;
}

/// The same, one loop per moment: smaller loop bodies (they must fit the instruction cache for
/// the large tables); the few coordinate loads are repeated per moment.
template <class Table, int D, int mu, class C, std::size_t... t>
[[gnu::always_inline]] inline C unrolled_moment_facet(const C* x, const C* y, std::index_sequence<t...>) {
    constexpr int k = unrolled_layout<Table, D>::partials;
    C acc[moment_count(D) * k] = {};
    C sum = 0;
    (unrolled_term<Table, D, Table::term_begin[mu] + t>(x, y, acc, sum), ...);
    return (acc[mu * k] + acc[mu * k + 1]) + (acc[mu * k + 2] + acc[mu * k + 3]);
}

template <class Table, int D, int mu, class C>
void unrolled_moment_chunk(const C* x, const C* y, int count, C* contribution) {
    constexpr auto terms = std::make_index_sequence<Table::term_begin[mu + 1] - Table::term_begin[mu]>{};
    for (int f = 0; f < count; ++f) contribution[f] = unrolled_moment_facet<Table, D, mu>(x + f, y + f, terms);
}

template <class Table, int D, int L, class C, int... mu>
void unrolled_split_chunk(const C* x, const C* y, int count, totals<C, moment_count(D)>& total,
                          std::integer_sequence<int, mu...>) {
    alignas(64) C contribution[chunk + L];
    auto one = [&](auto moment) {
        constexpr int m = decltype(moment)::value;
        unrolled_moment_chunk<Table, D, m>(x, y, count, contribution);
        for (int f = count; f % L != 0; ++f) contribution[f] = 0;
        C v[L] = {};
        for (int f = 0; f < count; f += L)
            for (int j = 0; j < L; ++j) v[j] += contribution[f + j];
        total.add(m, sum_lanes<L>(v));
    };
    (one(std::integral_constant<int, mu>{}), ...);
}

template <class Table, int D, int L, class T>
local_moments<double, D> unrolled_split(const std::vector<std::array<T, 2>>& points) {
    using C = double;
    local_moments<C, D> r;
    r.ref_x = points[0][0];
    r.ref_y = points[0][1];
    totals<C, moment_count(D)> total;
    for_each_chunk<Table::support>(points.data(), points.size(), r.ref_x, r.ref_y,
                                   [&](const C* x, const C* y, int count) {
                                       unrolled_split_chunk<Table, D, L>(x, y, count, total,
                                                                         std::make_integer_sequence<int, moment_count(D)>{});
                                   });
    for (int mu = 0; mu < moment_count(D); ++mu) r.m[mu] = total.value(mu);
    return r;
}

}  // namespace submoments_bench::proto
