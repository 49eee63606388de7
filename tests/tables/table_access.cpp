// SPDX-License-Identifier: MIT
#include "table_access.hpp"

#include <submoments/detail/exact/exact_contract.hpp>
#include <submoments/tables/builtin_exact.hpp>

#include "data/tensors.hpp"

#include <stdexcept>

namespace table_test {

namespace {

template <class Pool>
numbers decoded() {
    return {submoments::detail::decode_numbers(Pool::limbs, Pool::number_begin, Pool::number_negative,
                                               Pool::number_count)};
}

// The arrays of a tag, its exact table and its tensors.
template <class Tag, class Tensors>
scheme_tables tables_of() {
    using exact = typename Tag::exact;
    std::string stem(Tag::name);
    for (char& c : stem)
        if (c == '-') c = '_';
    return {stem,
            Tag::support,
            Tag::exact_max_degree,
            Tag::max_degree,
            Tag::term_width,
            Tag::mask_numerators,
            Tag::mask_denominator,
            Tag::term_count,
            Tag::term_begin,
            Tag::term_offsets,
            Tag::term_coefficients,
            decoded<exact>(),
            exact::term_numerator,
            exact::degree_denominator,
            decoded<Tensors>(),
            Tensors::tensor_begin,
            Tensors::tensor_numerator,
            Tensors::tensor_denominator,
            Tensors::gauge_numerator,
            Tensors::gauge_denominator,
            &Tensors::gauge_index[0][0]};
}

// The built-in schemes from the library's registry, each with its tensors from the tests' one
// (both generated from the same list, in the same order).
std::vector<scheme_tables> collect() {
    std::vector<scheme_tables> schemes;
    std::size_t i = 0;
    submoments::for_each_scheme([&](auto tag) {
        using Tag = decltype(tag);
        std::size_t k = 0;
        submoments_tensors::for_each_tensor([&](auto tensors) {
            using Tensors = decltype(tensors);
            if (k++ != i) return;
            if (Tensors::name != Tag::name) throw std::logic_error("the tensors do not follow the registry");
            if (Tensors::max_degree != Tag::exact_max_degree)
                throw std::logic_error("the tensors and the exact table stop at different degrees");
            schemes.push_back(tables_of<Tag, Tensors>());
        });
        ++i;
    });
    return schemes;
}

}  // namespace

const std::vector<scheme_tables>& all_schemes() {
    static const std::vector<scheme_tables> schemes = collect();
    return schemes;
}

const scheme_tables& scheme_named(const char* stem) {
    for (const auto& s : all_schemes())
        if (s.stem == stem) return s;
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
