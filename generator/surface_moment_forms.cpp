// SPDX-License-Identifier: MIT
// The exact first moments of the piece of limit surface around an extraordinary vertex or face,
// the 4-linear sibling of the volume forms (surface_forms.cpp): with the field x_i X / 4 (div =
// x_i), the first moments of the piece are the vector
//   M(P) = sum B_{l;abc} P_l det(P_a, P_b, P_c),   a < b < c,
// and B = Phi + T^T B with T the action of one step. Four points of R^3 are dependent,
// P_l det(P_a,P_b,P_c) - P_a det(P_l,P_b,P_c) + P_b det(P_l,P_a,P_c) - P_c det(P_l,P_a,P_b) = 0,
// so the terms are kept in a normal form, l not below a (a term with l < a is rewritten into the
// other three); in it B is unique and the system nonsingular (the eigenvalues of T are products
// of four eigenvalues of S of which three belong to distinct eigenvectors). The normal form is
// not kept by the rotation, so no orbits here: the configurations this is done for are small
// (Loop valences 3 and 4, Doo-Sabin triangles). Solved in stages by how many of the four indices
// lie outside the centre's ring, each by Dixon lifting, and checked exactly.

#include "surface_forms.hpp"
#include "surface_form_tools.hpp"

#include <submoments/detail/surfaces/extraordinary_operator.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>

namespace generator {

namespace {

struct normal_terms {
    int K;
    std::vector<std::array<int, 3>> triple;  // sorted triples by rank
    std::vector<int> triple_rank;            // (a * K + b) * K + c
    std::vector<int> id;                     // l * T + rank -> term, or -1 when l < a
    std::vector<std::array<int, 4>> term;    // (l, a, b, c)
    explicit normal_terms(int k) : K(k), triple_rank(static_cast<std::size_t>(k * k * k), -1) {
        for (int a = 0; a < K; ++a)
            for (int b = a + 1; b < K; ++b)
                for (int c = b + 1; c < K; ++c) {
                    triple_rank[static_cast<std::size_t>((a * K + b) * K + c)] = static_cast<int>(triple.size());
                    triple.push_back({a, b, c});
                }
        const int T = static_cast<int>(triple.size());
        id.assign(static_cast<std::size_t>(K * T), -1);
        for (int l = 0; l < K; ++l)
            for (int t = 0; t < T; ++t)
                if (l >= triple[static_cast<std::size_t>(t)][0]) {
                    id[static_cast<std::size_t>(l * T + t)] = static_cast<int>(term.size());
                    term.push_back({l, triple[static_cast<std::size_t>(t)][0], triple[static_cast<std::size_t>(t)][1],
                                    triple[static_cast<std::size_t>(t)][2]});
                }
    }
    int rank(int a, int b, int c, int& sign) const {
        sign = 1;
        if (a > b) std::swap(a, b), sign = -sign;
        if (b > c) std::swap(b, c), sign = -sign;
        if (a > b) std::swap(a, b), sign = -sign;
        if (a == b || b == c) return -1;
        return triple_rank[static_cast<std::size_t>((a * K + b) * K + c)];
    }
    // f(term, factor) for the normal form of value * P_l det(P_t) (t a sorted triple rank)
    template <class F>
    void reduce(int l, int t, F&& f) const {
        const int T = static_cast<int>(triple.size());
        const int i = id[static_cast<std::size_t>(l * T + t)];
        if (i >= 0) return f(i, 1);
        const auto [a, b, c] = triple[static_cast<std::size_t>(t)];
        int s;  // l < a < b < c: every triple below is sorted, every vector index above its smallest
        f(id[static_cast<std::size_t>(a * T + rank(l, b, c, s))], 1);
        f(id[static_cast<std::size_t>(b * T + rank(l, a, c, s))], -1);
        f(id[static_cast<std::size_t>(c * T + rank(l, a, b, s))], 1);
    }
};

// The first moments of a patch, (1/4) int X det(X, X_u, X_v), as the terms (l; a < b < c).
template <class Rules>
std::map<std::array<int, 4>, mpq_class> patch_moment_form() {
    const auto basis = patch_basis<Rules>();
    const bool triangle = Rules::shape == patch_shape::loop_triangle;
    const int P = Rules::net_size;
    std::vector<bivariate<mpq_class>> du, dv;
    for (const auto& b : basis) {
        du.push_back(submoments::detail::derivative(b, true));
        dv.push_back(submoments::detail::derivative(b, false));
    }
    // int N_l N_a N_b,u N_c,v = sum f_i g_j I(i + j), f = N_l N_a, g = N_b,u N_c,v
    std::vector<bivariate<mpq_class>> f, g;
    for (int l = 0; l < P; ++l)
        for (int a = 0; a < P; ++a) f.push_back(submoments::detail::product(basis[static_cast<std::size_t>(l)], basis[static_cast<std::size_t>(a)]));
    for (int b = 0; b < P; ++b)
        for (int c = 0; c < P; ++c) g.push_back(submoments::detail::product(du[static_cast<std::size_t>(b)], dv[static_cast<std::size_t>(c)]));
    const int fu = f[0].du, fv = f[0].dv;
    std::vector<submoments::detail::pairing<mpq_class>> with_g;
    for (const auto& q : g) with_g.emplace_back(q, fu, fv, triangle);
    std::vector<mpq_class> integral(static_cast<std::size_t>(P * P * P * P));
    for (int la = 0; la < P * P; ++la)
        for (int bc = 0; bc < P * P; ++bc) integral[static_cast<std::size_t>(la * P * P + bc)] = with_g[static_cast<std::size_t>(bc)](f[static_cast<std::size_t>(la)]);
    const auto I = [&](int l, int a, int b, int c) -> const mpq_class& {
        return integral[static_cast<std::size_t>(((l * P + a) * P + b) * P + c)];
    };
    std::map<std::array<int, 4>, mpq_class> t;
    const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {1, 0, 2}, {0, 2, 1}, {2, 1, 0}};
    for (int l = 0; l < P; ++l)
        for (int a = 0; a < P; ++a)
            for (int b = a + 1; b < P; ++b)
                for (int c = b + 1; c < P; ++c) {
                    const int idx[3] = {a, b, c};
                    mpq_class s = 0;
                    for (int p = 0; p < 6; ++p) {
                        const mpq_class& v = I(l, idx[perms[p][0]], idx[perms[p][1]], idx[perms[p][2]]);
                        if (p < 3) s += v;
                        else s -= v;
                    }
                    if (s != 0) t[{l, a, b, c}] = s / 4;
                }
    return t;
}

template <class Rules>
std::string moment_forms_of(int n, std::string& stats) {
    const auto start = std::chrono::steady_clock::now();
    const auto op = submoments::detail::build_extraordinary_operator<Rules, mpq_class>(n);
    if (!op.ok) fail("no operator at valence " + std::to_string(n));
    const int K = static_cast<int>(op.config_size);
    const int closed = static_cast<int>(op.closed_size);
    const normal_terms nt(K);
    const int T = static_cast<int>(nt.triple.size());
    const std::size_t N = nt.term.size();
    // Phi: the ring's patches pulled back through the rows.
    const auto form = patch_moment_form<Rules>();
    std::vector<mpq_class> phi(N, 0);
    const auto row = [&](std::size_t r, int k) -> const mpq_class& { return op.rows[r * static_cast<std::size_t>(K) + static_cast<std::size_t>(k)]; };
    for (std::size_t p = 0; p < op.annulus_count; ++p) {
        const mesh_index* net = &op.nets[p * Rules::net_size];
        std::map<std::array<int, 3>, std::vector<mpq_class>> by_triple;  // (a, b, c) -> sum_l t R_l (a K-vector)
        for (const auto& [labc, t] : form) {
            auto& v = by_triple[{labc[1], labc[2], labc[3]}];
            if (v.empty()) v.assign(static_cast<std::size_t>(K), 0);
            for (int k = 0; k < K; ++k)
                if (row(net[labc[0]], k) != 0) v[static_cast<std::size_t>(k)] += t * row(net[labc[0]], k);
        }
        for (const auto& [abc, v] : by_triple) {
            // the wedge of the three rows, on sorted triples
            std::vector<mpq_class> wedge(static_cast<std::size_t>(T), 0);
            for (int i = 0; i < K; ++i) {
                if (row(net[abc[0]], i) == 0) continue;
                for (int j = 0; j < K; ++j) {
                    if (j == i || row(net[abc[1]], j) == 0) continue;
                    const mpq_class wij = row(net[abc[0]], i) * row(net[abc[1]], j);
                    for (int k = 0; k < K; ++k) {
                        if (k == i || k == j || row(net[abc[2]], k) == 0) continue;
                        int s;
                        const int r = nt.rank(i, j, k, s);
                        if (s > 0) wedge[static_cast<std::size_t>(r)] += wij * row(net[abc[2]], k);
                        else wedge[static_cast<std::size_t>(r)] -= wij * row(net[abc[2]], k);
                    }
                }
            }
            for (int l = 0; l < K; ++l) {
                if (v[static_cast<std::size_t>(l)] == 0) continue;
                for (int r = 0; r < T; ++r) {
                    if (wedge[static_cast<std::size_t>(r)] == 0) continue;
                    const mpq_class value = v[static_cast<std::size_t>(l)] * wedge[static_cast<std::size_t>(r)];
                    nt.reduce(l, r, [&](int term, int sign) {
                        if (sign > 0) phi[static_cast<std::size_t>(term)] += value;
                        else phi[static_cast<std::size_t>(term)] -= value;
                    });
                }
            }
        }
    }
    // The integer operator S * D and its minors on sorted triples, times D^3.
    std::vector<mpq_class> s_entries;
    for (int r = 0; r < K; ++r)
        for (int k = 0; k < K; ++k) s_entries.push_back(row(static_cast<std::size_t>(r), k));
    const mpz_class D = lcm_of_denominators(s_entries);
    if (!D.fits_slong_p() || D > 100000) fail("the operator's denominators are too large");
    const long d = D.get_si();
    std::vector<std::int64_t> s(static_cast<std::size_t>(K * K));
    for (int r = 0; r < K; ++r)
        for (int k = 0; k < K; ++k) s[static_cast<std::size_t>(r * K + k)] = mpq_class(row(static_cast<std::size_t>(r), k) * D).get_num().get_si();
    const auto e = [&](int r, int k) { return s[static_cast<std::size_t>(r * K + k)]; };
    std::vector<std::vector<std::pair<int, std::int64_t>>> minors(static_cast<std::size_t>(T));  // per source triple
    for (int u = 0; u < T; ++u) {
        const auto [a, b, c] = nt.triple[static_cast<std::size_t>(u)];
        for (int t = 0; t < T; ++t) {
            const auto [i, j, l] = nt.triple[static_cast<std::size_t>(t)];
            const std::int64_t m = e(a, i) * (e(b, j) * e(c, l) - e(b, l) * e(c, j)) - e(a, j) * (e(b, i) * e(c, l) - e(b, l) * e(c, i)) +
                                   e(a, l) * (e(b, i) * e(c, j) - e(b, j) * e(c, i));
            if (m != 0) minors[static_cast<std::size_t>(u)].push_back({t, m});
        }
    }
    const std::int64_t d4 = static_cast<std::int64_t>(d) * d * d * d;
    // columns: the image of each unknown, in normal form, times D^4
    std::vector<std::map<int, std::int64_t>> image(N);
    for (std::size_t u = 0; u < N; ++u) {
        const auto [l, a, b, c] = nt.term[u];
        int sign;
        const int src = nt.rank(a, b, c, sign);
        for (int lp = 0; lp < K; ++lp) {
            if (e(l, lp) == 0) continue;
            for (const auto& [t, m] : minors[static_cast<std::size_t>(src)])
                nt.reduce(lp, t, [&](int target, int sg) { image[u][target] += sg * e(l, lp) * m; });
        }
    }
    const auto outside = [&](std::size_t t) {
        int c = 0;
        for (int x : nt.term[t]) c += x >= closed;
        return c;
    };
    std::vector<mpq_class> solution(N, 0);
    std::size_t largest = 0;
    for (int stage = 4; stage >= 0; --stage) {
        std::vector<std::size_t> unknowns;
        std::vector<int> slot(N, -1);
        for (std::size_t t = 0; t < N; ++t)
            if (outside(t) == stage) {
                slot[t] = static_cast<int>(unknowns.size());
                unknowns.push_back(t);
            }
        const std::size_t M = unknowns.size();
        largest = std::max(largest, M);
        // equation per target t: D^4 B_t - sum_u image[u][t] B_u = D^4 Phi_t
        std::vector<std::vector<std::int64_t>> b(M, std::vector<std::int64_t>(M, 0));
        std::vector<mpq_class> rhs(M);
        for (std::size_t e2 = 0; e2 < M; ++e2) {
            b[e2][e2] += d4;
            rhs[e2] = mpq_class(static_cast<long>(d4)) * phi[unknowns[e2]];
        }
        for (std::size_t u = 0; u < N; ++u) {
            if (outside(u) < stage) continue;
            for (const auto& [target, v] : image[u]) {
                if (v == 0) continue;
                const int row_slot = slot[static_cast<std::size_t>(target)];
                if (row_slot < 0) {
                    if (outside(static_cast<std::size_t>(target)) > stage && outside(u) < outside(static_cast<std::size_t>(target)))
                        fail("a term reaches an earlier stage");
                    continue;
                }
                if (slot[u] >= 0) b[static_cast<std::size_t>(row_slot)][static_cast<std::size_t>(slot[u])] -= v;
                else rhs[static_cast<std::size_t>(row_slot)] += mpq_class(static_cast<long>(v)) * solution[u];
            }
        }
        const mpz_class scale = lcm_of_denominators(rhs);
        std::vector<mpz_class> c(M);
        for (std::size_t e2 = 0; e2 < M; ++e2) c[e2] = mpq_class(rhs[e2] * scale).get_num();
        const std::vector<mpq_class> y = dixon(b, c);
        for (std::size_t e2 = 0; e2 < M; ++e2) solution[unknowns[e2]] = y[e2] / scale;
    }
    // the identity, exactly: B_t = Phi_t + sum_u image[u][t] / D^4 B_u
    std::vector<mpq_class> check = phi;
    for (std::size_t u = 0; u < N; ++u)
        for (const auto& [target, v] : image[u]) {
            mpq_class w(static_cast<long>(v), static_cast<unsigned long>(d4));
            w.canonicalize();
            check[static_cast<std::size_t>(target)] += w * solution[u];
        }
    for (std::size_t t = 0; t < N; ++t)
        if (check[t] != solution[t]) fail("the first-moment form is not invariant at valence " + std::to_string(n));
    std::ostringstream out;
    std::size_t written = 0;
    out << "    // valence " << n << ": " << K << " control points, " << N << " terms\n";
    out << "    {" << n << ", " << K << ", \"";
    for (std::size_t t = 0; t < N; ++t) {
        if (solution[t] == 0) continue;
        const auto [l, a, b, c] = nt.term[t];
        out << (written++ ? " " : "") << l << "," << a << "," << b << "," << c << "=" << solution[t].get_str();
    }
    out << "\"},\n";
    char line[200];
    std::snprintf(line, sizeof line, "%s n=%2d  K=%3d  first-moment terms %6zu  largest stage %5zu  %7.2f s\n", Rules::name, n,
                  K, N, largest, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    stats += line;
    return out.str();
}

}  // namespace

std::string moment_forms_header(const std::string& scheme, const std::vector<int>& valences) {
    std::string body, stats;
    for (int n : valences) {
        if (scheme == "loop") body += moment_forms_of<submoments::detail::loop_rules>(n, stats);
        else if (scheme == "doo-sabin") body += moment_forms_of<submoments::detail::doo_sabin_rules>(n, stats);
        else body += moment_forms_of<submoments::detail::catmull_clark_rules>(n, stats);
    }
    std::fputs(stats.c_str(), stdout);
    std::string stem = scheme;
    for (char& c : stem)
        if (c == '-') c = '_';
    return "// SPDX-License-Identifier: MIT\n"
           "// Generated by submoments-generate --surfaces (generator/surface_moment_forms.cpp). Do not edit.\n"
           "//\n"
           "// The exact first moments of the piece of the " + scheme + " limit surface around an\n"
           "// extraordinary " + std::string(scheme == "doo-sabin" ? "face" : "vertex") +
           ", with the field x_i X / 4: the vector\n"
           "//   M(P) = sum of B_{l;abc} P_l det(P_a, P_b, P_c),\n"
           "// P the configuration in the order of canonical_configuration; `forms` holds the terms\n"
           "// \"l,a,b,c=p/q\" (a < b < c, l >= a) separated by spaces, zeros left out. Solved and checked exactly.\n"
           "\n"
           "#pragma once\n"
           "\n"
           "namespace submoments::tables::surfaces {\n"
           "\n"
           "struct " + stem + "_moment_forms {\n"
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
