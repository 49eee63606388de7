#include "table_access.hpp"

#include <submoments/tables/chaikin.hpp>
#include <submoments/tables/chaikin_exact.hpp>
#include <submoments/tables/chaikin_tensor.hpp>
#include <submoments/tables/cubic_bspline.hpp>
#include <submoments/tables/cubic_bspline_exact.hpp>
#include <submoments/tables/cubic_bspline_tensor.hpp>
#include <submoments/tables/dual_c2_four_point.hpp>
#include <submoments/tables/dual_c2_four_point_exact.hpp>
#include <submoments/tables/dual_c2_four_point_tensor.hpp>
#include <submoments/tables/dual_three_point.hpp>
#include <submoments/tables/dual_three_point_exact.hpp>
#include <submoments/tables/dual_three_point_tensor.hpp>
#include <submoments/tables/four_point.hpp>
#include <submoments/tables/four_point_exact.hpp>
#include <submoments/tables/four_point_tensor.hpp>
#include <submoments/tables/linear.hpp>
#include <submoments/tables/linear_exact.hpp>
#include <submoments/tables/linear_tensor.hpp>
#include <submoments/tables/six_point.hpp>
#include <submoments/tables/six_point_exact.hpp>
#include <submoments/tables/six_point_tensor.hpp>

#include <cstring>
#include <stdexcept>

namespace table_test {

// One entry per scheme, naming the arrays of its three headers.
#define TABLE_TEST_SCHEME(stem)                                                                                    \
    scheme_tables {                                                                                                \
        #stem, submoments::tables::stem::support, submoments::tables::stem::max_degree,                            \
            submoments::tables::stem::term_width, submoments::tables::stem::mask_numerators,                       \
            submoments::tables::stem::mask_denominator, submoments::tables::stem::term_count,                      \
            submoments::tables::stem::term_begin, &submoments::tables::stem::term_offsets[0][0],                   \
            submoments::tables::stem::term_coefficients,                                                           \
            numbers{submoments::tables::stem##_exact::limbs, submoments::tables::stem##_exact::number_begin,       \
                    submoments::tables::stem##_exact::number_negative},                                            \
            submoments::tables::stem##_exact::term_count, submoments::tables::stem##_exact::term_begin,            \
            &submoments::tables::stem##_exact::term_offsets[0][0], submoments::tables::stem##_exact::term_numerator, \
            submoments::tables::stem##_exact::degree_denominator,                                                  \
            numbers{submoments::tables::stem##_tensor::limbs, submoments::tables::stem##_tensor::number_begin,     \
                    submoments::tables::stem##_tensor::number_negative},                                           \
            submoments::tables::stem##_tensor::tensor_begin, submoments::tables::stem##_tensor::tensor_numerator,  \
            submoments::tables::stem##_tensor::tensor_denominator,                                                 \
            submoments::tables::stem##_tensor::gauge_numerator,                                                    \
            submoments::tables::stem##_tensor::gauge_denominator,                                                  \
            &submoments::tables::stem##_tensor::gauge_index[0][0],                                                 \
    }

const std::vector<scheme_tables>& all_schemes() {
    static const std::vector<scheme_tables> schemes{
        TABLE_TEST_SCHEME(linear),           TABLE_TEST_SCHEME(chaikin),    TABLE_TEST_SCHEME(cubic_bspline),
        TABLE_TEST_SCHEME(dual_three_point), TABLE_TEST_SCHEME(four_point), TABLE_TEST_SCHEME(dual_c2_four_point),
        TABLE_TEST_SCHEME(six_point),
    };
    return schemes;
}

const scheme_tables& scheme_named(const char* stem) {
    for (const auto& s : all_schemes())
        if (std::strcmp(s.stem, stem) == 0) return s;
    throw std::invalid_argument(stem);
}

stored_tensor tensor_of(const scheme_tables& s, int degree, bool gauge) {
    stored_tensor t;
    const std::uint32_t* numerator = gauge ? s.gauge_numerator : s.tensor_numerator;
    t.denominator = s.tensor_numbers[(gauge ? s.gauge_denominator : s.tensor_denominator)[degree]];
    for (std::uint32_t e = s.tensor_begin[degree]; e < s.tensor_begin[degree + 1]; ++e)
        t.numerators.push_back(s.tensor_numbers[numerator[e]]);
    return t;
}

}  // namespace table_test
