#include <submoments/status.hpp>

#include <catch2/catch.hpp>

#include <cstring>
#include <string>

using submoments::result;
using submoments::status;

TEST_CASE("status: describe gives a distinct sentence for every status") {
    const status all[] = {status::ok, status::no_points, status::non_finite_input, status::zero_area};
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
