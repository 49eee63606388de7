// SPDX-License-Identifier: MIT
#pragma once
// Uniform access to the three generated headers of every scheme, for the table tests.
// Only reads the data; every check lives in the tests.

#include <gmpxx.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace table_test {

/// The number pool of one generated header, decoded.
struct numbers {
    std::vector<mpz_class> values;
    const mpz_class& operator[](std::size_t i) const { return values[i]; }
};

struct scheme_tables {
    std::string stem;  // the tag's name, with _ for -
    int support;
    int max_degree;         // of the exact table and the tensors (Tag::exact_max_degree)
    int double_max_degree;  // of the double table (Tag::max_degree), which may go further
    int term_width;
    // <stem>.hpp: the tag
    const std::int64_t* mask_numerators;
    std::int64_t mask_denominator;
    std::size_t term_count;
    const std::uint32_t* term_begin;
    const std::uint8_t* term_offsets;  // term_count rows of term_width
    const double* term_coefficients;
    // <stem>_exact.hpp (the terms are the tag's)
    numbers exact_numbers;
    const std::uint32_t* term_numerator;
    const std::uint32_t* degree_denominator;
    // tests/tables/data/<stem>_tensor.hpp
    numbers tensor_numbers;
    const std::uint32_t* tensor_begin;
    const std::uint32_t* tensor_numerator;
    const std::uint32_t* tensor_denominator;
    const std::uint32_t* gauge_numerator;
    const std::uint32_t* gauge_denominator;
    const std::uint8_t* gauge_index;  // max_degree + 1 rows of max_degree + 2

    int moment_count() const { return (max_degree + 1) * (max_degree + 2) / 2; }
    int double_moment_count() const { return (double_max_degree + 1) * (double_max_degree + 2) / 2; }
    mpq_class mask(int j) const { return j < 0 || j > support ? mpq_class(0) : mpq_class(mask_numerators[j], mask_denominator); }
    /// Exact coefficient of global-form term t, whose moment has degree d.
    mpq_class exact_coefficient(std::size_t t, int d) const {
        mpq_class c(exact_numbers[term_numerator[t]], exact_numbers[degree_denominator[d]]);
        c.canonicalize();
        return c;
    }
};

/// A^(d) or X^(d) as integer numerators (reduced storage) over one denominator.
struct stored_tensor {
    std::vector<mpz_class> numerators;
    mpz_class denominator;
};

stored_tensor tensor_of(const scheme_tables& s, int degree, bool gauge);

/// The seven schemes in the library's order.
const std::vector<scheme_tables>& all_schemes();
const scheme_tables& scheme_named(const char* stem);

}  // namespace table_test
