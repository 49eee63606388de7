#pragma once
// Writing the verified forms of one scheme as C++ headers: data only.

#include "forms.hpp"
#include "schemes.hpp"

#include <gmpxx.h>

#include <string>
#include <vector>

namespace generator {

/// The double nearest to q (ties to even); q must be zero or within the normal range.
double nearest_double(const mpq_class& q);

struct scheme_headers {
    std::string tables;   // <stem>.hpp: the global form in double
    std::string exact;    // <stem>_exact.hpp: the global form, exact
    std::string tensor;   // <stem>_tensor.hpp: the per-facet tensors A and X, exact
};

/// The three headers of one scheme; `forms` holds degrees 0, 1, .. in order.
scheme_headers emit_headers(const scheme_spec& scheme, const std::vector<degree_forms>& forms);

}  // namespace generator
