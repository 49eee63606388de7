// SPDX-License-Identifier: MIT
#include <submoments/detail/reason.hpp>
#include <submoments/status.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>

using submoments::result;
using submoments::status;

TEST_CASE("status: describe gives a distinct sentence for every status") {
    const status all[] = {status::ok,          status::no_points,      status::non_finite_input,
                          status::zero_area,   status::no_table,       status::empty_extent,
                          status::unreachable, status::not_converged,  status::no_scheme,
                          status::malformed_text, status::invalid_mesh, status::unsupported_mesh,
                          status::irrational_weights};
    for (status a : all) {
        CHECK(std::strlen(submoments::describe(a)) > 1);
        for (status b : all) {
            if (a != b) CHECK(std::string(submoments::describe(a)) != submoments::describe(b));
        }
    }
    static_assert(submoments::describe(status::ok)[0] == 'o', "describe is constexpr");
}

TEST_CASE("status: result holds a value or says why it has none") {
    const result<double> good(2.5);
    CHECK(good);
    CHECK(good.status() == status::ok);
    CHECK(*good == 2.5);
    CHECK(good.value() == 2.5);

    const result<double> bad(status::zero_area);
    CHECK_FALSE(bad);
    CHECK(bad.status() == status::zero_area);
    CHECK(bad.value() == 0);  // initialised, never garbage

    struct pair {
        int a = 1;
        int b = 2;
    };
    const result<pair> p(pair{3, 4});
    CHECK(p->a == 3);
    CHECK(p->b == 4);
}

namespace {
// A value whose failures carry a sentence of their own, as the solver's do.
struct solved_thing {
    int value = 0;
};
}  // namespace

namespace submoments::detail {
template <>
struct carries_reason<solved_thing> : std::true_type {};
}  // namespace submoments::detail

TEST_CASE("status: message() is the call's own sentence when it gave one, else describe(status())") {
    const result<double> bad(status::zero_area);
    CHECK(bad.message() == submoments::describe(status::zero_area));
    CHECK(result<double>(1.0).message() == "ok");
    const result<solved_thing> why(status::no_scheme, std::string("degree 1: the nullspace of E - I has dimension 3"));
    CHECK_FALSE(why);
    CHECK(why.status() == status::no_scheme);
    CHECK(why.message() == "degree 1: the nullspace of E - I has dimension 3");
    CHECK(result<solved_thing>(status::no_scheme).message() == submoments::describe(status::no_scheme));
    CHECK(result<solved_thing>(solved_thing{7})->value == 7);
    // Only the values that carry a sentence pay for it: the evaluators' results stay small.
    static_assert(sizeof(result<double>) <= 2 * sizeof(double), "no string in an evaluator's result");
}

TEST_CASE("status: a default-constructed result is not ok, so that an array of them reads as not computed") {
    const result<double> nothing;
    CHECK_FALSE(nothing);
    CHECK(nothing.status() == status::no_points);
    CHECK(*nothing == 0);
}

namespace {
result<std::array<double, 2>> make_pair_result() { return result<std::array<double, 2>>(std::array<double, 2>{1.5, -2.5}); }
}  // namespace

TEST_CASE("status: value and operator* of a temporary result return the value, not a reference") {
    // A reference into the temporary would dangle in a range-for over *f(): the temporary
    // result dies before the loop body runs (AddressSanitizer reports the read).
    using V = std::array<double, 2>;
    static_assert(std::is_same_v<decltype(*make_pair_result()), V>, "operator* && returns by value");
    static_assert(std::is_same_v<decltype(make_pair_result().value()), V>, "value() && returns by value");
    static_assert(std::is_same_v<decltype(*std::declval<const result<V>&>()), const V&>, "operator* const& by reference");
    double sum = 0;
    int count = 0;
    for (double c : *make_pair_result()) {
        sum += c;
        ++count;
    }
    for (double c : make_pair_result().value()) sum += c;
    CHECK(count == 2);
    CHECK(sum == -2.0);
    const V moved = *make_pair_result();
    CHECK(moved[0] == 1.5);
}
