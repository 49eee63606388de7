// SPDX-License-Identifier: MIT
// The exact volume of the piece of limit surface around an extraordinary vertex (Catmull-Clark,
// Loop) or face (Doo-Sabin), as in Hakenberg, Reif, Schaefer and Warren's volume of subdivision
// surfaces: with the cone field F = X / 3 (div F = 1), the piece's flux is a trilinear form of
// its configuration P_0 .. P_{K-1} (extraordinary_operator.hpp),
//   V(P) = sum_{i<j<l} A_ijl det(P_i, P_j, P_l),
// and since the piece is the annulus of the next level plus the piece of the next level, whose
// configuration is S P,
//   A = Phi + (Lambda^3 S)^T A,
// Phi the annulus' form (its patches' cone volumes pulled back through the operator's rows).
// Lambda^3 S has the eigenvalues lambda_i lambda_j lambda_l of three distinct eigenvectors of S,
// of which one only has eigenvalue 1: the system is nonsingular. A is invariant under the
// configuration's rotation, which leaves one unknown per orbit; S is block lower triangular
// (the centre's ring is closed), so the unknowns are solved in stages by how many of their three
// indices lie outside the ring. Each stage is solved modulo a prime and lifted p-adically
// (Dixon), and the whole system is checked exactly afterwards.

#include "surface_forms.hpp"
#include "surface_form_tools.hpp"

#include <submoments/detail/surfaces/exact_patch.hpp>
#include <submoments/detail/surfaces/extraordinary_operator.hpp>
#include <submoments/solver/dixon.hpp>
#include <submoments/solver/modular.hpp>

#include <gmpxx.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace generator {

namespace {

// The cone volume of a patch, (1/3) int det(X, X_u, X_v), as sum over a < b < c of
// t[a][b][c] det(P_a, P_b, P_c).
template <class Rules>
std::map<std::array<int, 3>, mpq_class> patch_cone_form() {
    const auto basis = patch_basis<Rules>();
    const bool triangle = Rules::shape == patch_shape::loop_triangle;
    const int P = Rules::net_size;
    std::vector<bivariate<mpq_class>> du, dv;
    for (const auto& b : basis) {
        du.push_back(submoments::detail::derivative(b, true));
        dv.push_back(submoments::detail::derivative(b, false));
    }
    // I[a][b][c] = int N_a N_b,u N_c,v
    std::vector<mpq_class> integral(static_cast<std::size_t>(P * P * P));
    for (int a = 0; a < P; ++a)
        for (int b = 0; b < P; ++b) {
            const bivariate<mpq_class> ab = submoments::detail::product(basis[static_cast<std::size_t>(a)], du[static_cast<std::size_t>(b)]);
            for (int c = 0; c < P; ++c) {
                const auto abc = submoments::detail::product(ab, dv[static_cast<std::size_t>(c)]);
                mpq_class s = 0;
                for (int y = 0; y <= abc.dv; ++y)
                    for (int x = 0; x <= abc.du; ++x)
                        if (abc.at(x, y) != 0) s += abc.at(x, y) * submoments::detail::monomial_integral<mpq_class>(x, y, triangle);
                integral[static_cast<std::size_t>((a * P + b) * P + c)] = s;
            }
        }
    std::map<std::array<int, 3>, mpq_class> t;
    const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {1, 0, 2}, {0, 2, 1}, {2, 1, 0}};
    for (int a = 0; a < P; ++a)
        for (int b = a + 1; b < P; ++b)
            for (int c = b + 1; c < P; ++c) {
                const int idx[3] = {a, b, c};
                mpq_class s = 0;
                for (int p = 0; p < 6; ++p) {
                    const mpq_class& v = integral[static_cast<std::size_t>((idx[perms[p][0]] * P + idx[perms[p][1]]) * P + idx[perms[p][2]])];
                    if (p < 3) s += v;
                    else s -= v;
                }
                if (s != 0) t[{a, b, c}] = s / 3;
            }
    return t;
}

// Sorted triples i < j < l of 0 .. K-1, ranked.
struct triples {
    int K;
    std::vector<std::array<int, 3>> list;
    std::vector<int> rank;  // at (i * K + j) * K + l for i < j < l
    explicit triples(int k) : K(k), rank(static_cast<std::size_t>(k * k * k), -1) {
        for (int i = 0; i < K; ++i)
            for (int j = i + 1; j < K; ++j)
                for (int l = j + 1; l < K; ++l) {
                    rank[static_cast<std::size_t>((i * K + j) * K + l)] = static_cast<int>(list.size());
                    list.push_back({i, j, l});
                }
    }
    // the rank of {a, b, c} (distinct) and the sign of sorting them
    int of(int a, int b, int c, int& sign) const {
        sign = 1;
        if (a > b) std::swap(a, b), sign = -sign;
        if (b > c) std::swap(b, c), sign = -sign;
        if (a > b) std::swap(a, b), sign = -sign;
        return rank[static_cast<std::size_t>((a * K + b) * K + c)];
    }
};

template <class Rules>
std::string forms_of(int n, std::string& stats) {
    const auto start = std::chrono::steady_clock::now();
    const auto op = submoments::detail::build_extraordinary_operator<Rules, mpq_class>(n);
    if (!op.ok) fail("no operator at valence " + std::to_string(n));
    const int K = static_cast<int>(op.config_size);
    const int closed = static_cast<int>(op.closed_size);
    const triples tri(K);
    const std::size_t T = tri.list.size();
    // Phi: the annulus' cone volumes through the rows.
    const auto cone = patch_cone_form<Rules>();
    std::vector<mpq_class> phi(T, 0);
    std::vector<std::vector<std::pair<int, mpq_class>>> sparse_rows(op.row_count);
    for (std::size_t r = 0; r < op.row_count; ++r)
        for (int k = 0; k < K; ++k)
            if (op.rows[r * static_cast<std::size_t>(K) + static_cast<std::size_t>(k)] != 0)
                sparse_rows[r].push_back({k, op.rows[r * static_cast<std::size_t>(K) + static_cast<std::size_t>(k)]});
    for (std::size_t a = 0; a < op.annulus_count; ++a) {
        const mesh_index* net = &op.nets[a * Rules::net_size];
        for (const auto& [abc, t] : cone) {
            const auto& ra = sparse_rows[net[abc[0]]];
            const auto& rb = sparse_rows[net[abc[1]]];
            const auto& rc = sparse_rows[net[abc[2]]];
            for (const auto& [i, wi] : ra)
                for (const auto& [j, wj] : rb) {
                    if (j == i) continue;
                    const mpq_class wij = t * wi * wj;
                    for (const auto& [l, wl] : rc) {
                        if (l == i || l == j) continue;
                        int sign;
                        const int k = tri.of(i, j, l, sign);
                        if (sign > 0) phi[static_cast<std::size_t>(k)] += wij * wl;
                        else phi[static_cast<std::size_t>(k)] -= wij * wl;
                    }
                }
        }
    }
    // Orbits of the rotation on sorted triples, each element with its sign against the first.
    std::vector<int> orbit(T, -1), orbit_sign(T, 0);
    std::vector<std::size_t> representative;
    std::vector<bool> vanishing;
    for (std::size_t t = 0; t < T; ++t) {
        if (orbit[t] >= 0) continue;
        const int id = static_cast<int>(representative.size());
        representative.push_back(t);
        bool zero = false;
        std::array<int, 3> cur = tri.list[t];
        int sign = 1;
        std::size_t at = t;
        while (orbit[at] < 0) {
            orbit[at] = id;
            orbit_sign[at] = sign;
            std::array<int, 3> next = {static_cast<int>(op.rotation[static_cast<std::size_t>(cur[0])]),
                                       static_cast<int>(op.rotation[static_cast<std::size_t>(cur[1])]),
                                       static_cast<int>(op.rotation[static_cast<std::size_t>(cur[2])])};
            int s;
            at = static_cast<std::size_t>(tri.of(next[0], next[1], next[2], s));
            sign *= s;
            cur = tri.list[at];
        }
        if (at == t && orbit_sign[t] != sign) zero = true;  // back to itself with the other sign
        vanishing.push_back(zero);
    }
    const std::size_t orbits = representative.size();
    // The integer operator: S scaled by the common denominator D of its entries.
    std::vector<mpq_class> s_entries;
    for (int r = 0; r < K; ++r)
        for (int k = 0; k < K; ++k) s_entries.push_back(op.rows[static_cast<std::size_t>(r * K + k)]);
    const mpz_class D = lcm_of_denominators(s_entries);
    if (!D.fits_slong_p() || D > 2000000) fail("the operator's denominators are too large");
    const long d = D.get_si();
    std::vector<std::int64_t> s(static_cast<std::size_t>(K * K));
    for (int r = 0; r < K; ++r)
        for (int k = 0; k < K; ++k) {
            const mpq_class v = op.rows[static_cast<std::size_t>(r * K + k)] * D;
            s[static_cast<std::size_t>(r * K + k)] = v.get_num().get_si();
        }
    const std::int64_t d3 = static_cast<std::int64_t>(d) * d * d;
    const auto minor = [&](int a, int b, int c, int i, int j, int l) -> std::int64_t {
        const auto e = [&](int r, int k) { return s[static_cast<std::size_t>(r * K + k)]; };
        return e(a, i) * (e(b, j) * e(c, l) - e(b, l) * e(c, j)) - e(a, j) * (e(b, i) * e(c, l) - e(b, l) * e(c, i)) +
               e(a, l) * (e(b, i) * e(c, j) - e(b, j) * e(c, i));
    };
    const auto outside = [&](std::size_t t) {
        int c = 0;
        for (int x : tri.list[t]) c += x >= closed;
        return c;
    };
    // Rows of S with an entry in a column: the only rows a minor on that column can use.
    std::vector<std::vector<int>> column_rows(static_cast<std::size_t>(K));
    for (int r = 0; r < K; ++r)
        for (int k = 0; k < K; ++k)
            if (s[static_cast<std::size_t>(r * K + k)] != 0) column_rows[static_cast<std::size_t>(k)].push_back(r);
    // The equations, one per orbit: D^3 A_t - sum_u D^3 minor(S; u; t) A_u = D^3 Phi_t.
    std::vector<mpq_class> solution(orbits, 0);
    const mpz_class phi_scale = lcm_of_denominators(phi);
    std::size_t largest = 0;
    for (int stage = 3; stage >= 0; --stage) {
        std::vector<std::size_t> unknowns;  // orbit ids of this stage
        std::vector<int> slot(orbits, -1);
        for (std::size_t o = 0; o < orbits; ++o)
            if (!vanishing[o] && outside(representative[o]) == stage) {
                slot[o] = static_cast<int>(unknowns.size());
                unknowns.push_back(o);
            }
        const std::size_t N = unknowns.size();
        largest = std::max(largest, N);
        std::vector<std::vector<std::int64_t>> b(N, std::vector<std::int64_t>(N, 0));
        std::vector<mpq_class> known(N, 0);  // the later stages' terms, moved to the right
        for (std::size_t e = 0; e < N; ++e) {
            const std::size_t t = representative[unknowns[e]];
            const auto [i, j, l] = tri.list[t];
            b[e][e] += d3;
            std::vector<int> rows;
            for (int x : {i, j, l})
                for (int r : column_rows[static_cast<std::size_t>(x)]) rows.push_back(r);
            std::sort(rows.begin(), rows.end());
            rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
            for (std::size_t ia = 0; ia < rows.size(); ++ia)
                for (std::size_t ib = ia + 1; ib < rows.size(); ++ib)
                    for (std::size_t ic = ib + 1; ic < rows.size(); ++ic) {
                        const std::int64_t mnr = minor(rows[ia], rows[ib], rows[ic], i, j, l);
                        if (mnr == 0) continue;
                        int sign;
                        const std::size_t u = static_cast<std::size_t>(tri.of(rows[ia], rows[ib], rows[ic], sign));
                        const int o = orbit[u];
                        if (vanishing[static_cast<std::size_t>(o)]) continue;
                        const std::int64_t coefficient = -mnr * orbit_sign[u];
                        if (slot[static_cast<std::size_t>(o)] >= 0) b[e][static_cast<std::size_t>(slot[static_cast<std::size_t>(o)])] += coefficient;
                        else if (outside(representative[static_cast<std::size_t>(o)]) > stage)
                            known[e] -= mpq_class(static_cast<long>(coefficient)) * solution[static_cast<std::size_t>(o)];
                        else fail("a minor reaches an earlier stage");
                    }
        }
        // right-hand sides as integers: (D^3 Phi_t + known) times their common denominator
        std::vector<mpq_class> rhs(N);
        for (std::size_t e = 0; e < N; ++e)
            rhs[e] = mpq_class(d3) * phi[representative[unknowns[e]]] * orbit_sign[representative[unknowns[e]]] + known[e];
        const mpz_class scale = lcm_of_denominators(rhs);
        std::vector<mpz_class> c(N);
        for (std::size_t e = 0; e < N; ++e) c[e] = mpq_class(rhs[e] * scale).get_num();
        const std::vector<mpq_class> y = dixon(b, c);
        for (std::size_t e = 0; e < N; ++e) solution[unknowns[e]] = y[e] / scale;
    }
    (void)phi_scale;
    // The whole identity, exactly, on every triple: A_t = Phi_t + sum_u minor(S; u; t) A_u.
    const auto value_of = [&](std::size_t t) {
        const int o = orbit[t];
        return vanishing[static_cast<std::size_t>(o)] ? mpq_class(0) : solution[static_cast<std::size_t>(o)] * orbit_sign[t];
    };
    for (std::size_t t = 0; t < T; ++t) {
        const auto [i, j, l] = tri.list[t];
        std::vector<int> rows;
        for (int x : {i, j, l})
            for (int r : column_rows[static_cast<std::size_t>(x)]) rows.push_back(r);
        std::sort(rows.begin(), rows.end());
        rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
        mpq_class sum = phi[t];
        for (std::size_t ia = 0; ia < rows.size(); ++ia)
            for (std::size_t ib = ia + 1; ib < rows.size(); ++ib)
                for (std::size_t ic = ib + 1; ic < rows.size(); ++ic) {
                    const std::int64_t mnr = minor(rows[ia], rows[ib], rows[ic], i, j, l);
                    if (mnr == 0) continue;
                    int sign;
                    const std::size_t u = static_cast<std::size_t>(tri.of(rows[ia], rows[ib], rows[ic], sign));
                    mpq_class weight(static_cast<long>(mnr), static_cast<unsigned long>(d3));
                    weight.canonicalize();
                    sum += weight * value_of(u);
                }
        if (sum != value_of(t)) fail("the form is not invariant at valence " + std::to_string(n));
    }
    std::ostringstream out;
    std::size_t written = 0;
    out << "    // valence " << n << ": " << K << " control points, " << orbits << " orbits\n";
    out << "    {" << n << ", " << K << ", \"";
    for (std::size_t o = 0; o < orbits; ++o) {
        if (vanishing[o] || solution[o] == 0) continue;
        const auto [i, j, l] = tri.list[representative[o]];
        out << (written++ ? " " : "") << i << "," << j << "," << l << "=" << solution[o].get_str();
    }
    out << "\"},\n";
    char line[200];
    std::snprintf(line, sizeof line, "%s n=%2d  K=%3d  orbits %5zu  largest stage %5zu  %7.2f s\n", Rules::name, n, K, orbits,
                  largest, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    stats += line;
    return out.str();
}

}  // namespace

std::string volume_forms_header(const std::string& scheme, const std::vector<int>& valences) {
    std::string body, stats;
    for (int n : valences) {
        if (scheme == "catmull-clark") body += forms_of<submoments::detail::catmull_clark_rules>(n, stats);
        else if (scheme == "loop") body += forms_of<submoments::detail::loop_rules>(n, stats);
        else body += forms_of<submoments::detail::doo_sabin_rules>(n, stats);
    }
    std::fputs(stats.c_str(), stdout);
    std::string stem = scheme;
    for (char& c : stem)
        if (c == '-') c = '_';
    return "// SPDX-License-Identifier: MIT\n"
           "// Generated by submoments-generate --surfaces (generator/surface_forms.cpp). Do not edit.\n"
           "//\n"
           "// The exact volume of the piece of the " + scheme + " limit surface around an extraordinary\n"
           "// " + std::string(scheme == "doo-sabin" ? "face" : "vertex") +
           " (the region of extraordinary_operator.hpp), with the cone field X / 3:\n"
           "//   V(P) = sum over i < j < l of A_ijl det(P_i, P_j, P_l),\n"
           "// P the configuration in the order of canonical_configuration. A is invariant under the\n"
           "// configuration's rotation; `forms` holds one triple per orbit and its value, \"i,j,l=p/q\",\n"
           "// separated by spaces (triples whose value is 0 left out). Solved and checked exactly.\n"
           "\n"
           "#pragma once\n"
           "\n"
           "namespace submoments::tables::surfaces {\n"
           "\n"
           "struct " + stem + "_volume_forms {\n"
           "    struct entry {\n"
           "        int valence;\n"
           "        int config_size;\n"
           "        const char* forms;\n"
           "    };\n"
           "    static constexpr entry valences[] = {\n" +
           body +
           "    };\n"
           "};\n"
           "\n"
           "}  // namespace submoments::tables::surfaces\n";
}

}  // namespace generator
