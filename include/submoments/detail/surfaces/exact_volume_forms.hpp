// SPDX-License-Identifier: MIT
#pragma once
// The exact volume and first moments of the irregular piece around an extraordinary vertex or
// face, from the generated forms (tables/surfaces/*_volume_forms.hpp, generator/surface_forms.cpp;
// *_moment_forms.hpp, generator/surface_moment_forms.cpp):
//   V(P) = sum over i < j < l of A_ijl det(P_i, P_j, P_l),
//   M(P) = sum of B_{l;abc} P_l det(P_a, P_b, P_c),
// over the piece's configuration P, with the cone fields X / 3 and x_i X / 4 that exact_patch.hpp
// integrates over the regular patches too. The volume tables hold one triple per orbit of the
// configuration's rotation; the other triples follow from the operator's rotation. For exact
// types only.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "../../tables/surfaces/catmull_clark_volume_forms.hpp"
#include "../../tables/surfaces/doo_sabin_moment_forms.hpp"
#include "../../tables/surfaces/doo_sabin_volume_forms.hpp"
#include "../../tables/surfaces/loop_moment_forms.hpp"
#include "../../tables/surfaces/loop_volume_forms.hpp"
#include "scheme_rules.hpp"

namespace submoments::detail {

/// One term of a volume form: A_ijl for the triple (i, j, l), any order.
template <class C>
struct volume_term {
    mesh_index i, j, l;
    C value;
};

template <class Rules>
struct volume_form_table;
template <>
struct volume_form_table<catmull_clark_rules> {
    using type = tables::surfaces::catmull_clark_volume_forms;
};
template <>
struct volume_form_table<loop_rules> {
    using type = tables::surfaces::loop_volume_forms;
};
template <>
struct volume_form_table<doo_sabin_rules> {
    using type = tables::surfaces::doo_sabin_volume_forms;
};

template <class Rules>
struct moment_form_table {
    struct none {
        struct entry {
            int valence;
            int config_size;
            const char* forms;
        };
        static constexpr entry valences[] = {{0, 0, ""}};
    };
    using type = none;
};
template <>
struct moment_form_table<loop_rules> {
    using type = tables::surfaces::loop_moment_forms;
};
template <>
struct moment_form_table<doo_sabin_rules> {
    using type = tables::surfaces::doo_sabin_moment_forms;
};

/// Whether the tables hold the first-moment form of valence (or face size) n.
template <class Rules>
bool has_moment_form(int n) {
    for (const auto& e : moment_form_table<Rules>::type::valences)
        if (e.valence == n && n > 0) return true;
    return false;
}

/// One term of a first-moment form: B_{l;abc}.
template <class C>
struct moment_term {
    mesh_index l, a, b, c;
    C value;
};

/// The terms of the first-moment form of valence n; empty when the table has none.
template <class Rules, class C>
std::vector<moment_term<C>> moment_form_terms(int n) {
    std::vector<moment_term<C>> terms;
    for (const auto& e : moment_form_table<Rules>::type::valences) {
        if (e.valence != n) continue;
        const char* p = e.forms;
        while (*p) {
            while (*p == ' ') ++p;
            if (!*p) break;
            mesh_index idx[4] = {0, 0, 0, 0};
            for (int k = 0; k < 4; ++k) {
                while (*p >= '0' && *p <= '9') idx[k] = idx[k] * 10 + static_cast<mesh_index>(*p++ - '0');
                ++p;  // ',' or '='
            }
            const char* end = std::strchr(p, ' ');
            const std::string number = end ? std::string(p, end) : std::string(p);
            p = end ? end : p + number.size();
            terms.push_back({idx[0], idx[1], idx[2], idx[3], C(number)});
        }
    }
    return terms;
}

/// M(P) for the configuration's points.
template <class C>
std::array<C, 3> form_first_moments(const std::vector<moment_term<C>>& terms, const std::vector<std::array<C, 3>>& p) {
    std::array<C, 3> sum{C(0), C(0), C(0)};
    for (const auto& t : terms) {
        const auto& a = p[t.a];
        const auto& b = p[t.b];
        const auto& c = p[t.c];
        const C det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                      a[2] * (b[0] * c[1] - b[1] * c[0]);
        const C w = t.value * det;
        for (std::size_t i = 0; i < 3; ++i) sum[i] += w * p[t.l][i];
    }
    return sum;
}

/// Whether the tables hold the volume form of valence (or face size) n.
template <class Rules>
bool has_volume_form(int n) {
    for (const auto& e : volume_form_table<Rules>::type::valences)
        if (e.valence == n) return true;
    return false;
}

/// The valences the tables hold, for messages: "3, 5 and 6".
template <class Rules>
std::string volume_form_valences() {
    std::string s;
    const std::size_t count = sizeof(volume_form_table<Rules>::type::valences) / sizeof(volume_form_table<Rules>::type::valences[0]);
    for (std::size_t k = 0; k < count; ++k) {
        if (k > 0) s += k + 1 == count ? " and " : ", ";
        s += std::to_string(volume_form_table<Rules>::type::valences[k].valence);
    }
    return s;
}

/// Every term of the form of valence n: the table's triples and their rotations (`rotation`
/// the configuration's, extraordinary_operator::rotation). Empty when the table has none.
template <class Rules, class C>
std::vector<volume_term<C>> volume_form_terms(int n, const std::vector<mesh_index>& rotation) {
    std::vector<volume_term<C>> terms;
    for (const auto& e : volume_form_table<Rules>::type::valences) {
        if (e.valence != n) continue;
        const char* p = e.forms;
        while (*p) {
            while (*p == ' ') ++p;
            if (!*p) break;
            mesh_index idx[3] = {0, 0, 0};
            for (int k = 0; k < 3; ++k) {
                while (*p >= '0' && *p <= '9') idx[k] = idx[k] * 10 + static_cast<mesh_index>(*p++ - '0');
                ++p;  // ',' or '='
            }
            const char* end = std::strchr(p, ' ');
            const std::string number = end ? std::string(p, end) : std::string(p);
            p = end ? end : p + number.size();
            const C value(number);
            // the orbit: rotated until it comes back
            mesh_index t[3] = {idx[0], idx[1], idx[2]};
            for (std::size_t s = 0; s < rotation.size(); ++s) {
                terms.push_back({t[0], t[1], t[2], value});
                for (mesh_index& x : t) x = rotation[x];
                mesh_index a[3] = {t[0], t[1], t[2]}, b[3] = {idx[0], idx[1], idx[2]};
                std::sort(a, a + 3);
                std::sort(b, b + 3);
                if (a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) break;
            }
        }
    }
    return terms;
}

/// V(P) for the configuration's points.
template <class C>
C form_volume(const std::vector<volume_term<C>>& terms, const std::vector<std::array<C, 3>>& p) {
    C sum = 0;
    for (const auto& t : terms) {
        const auto& a = p[t.i];
        const auto& b = p[t.j];
        const auto& c = p[t.l];
        const C det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                      a[2] * (b[0] * c[1] - b[1] * c[0]);
        sum += t.value * det;
    }
    return sum;
}

}  // namespace submoments::detail
