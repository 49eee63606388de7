// SPDX-License-Identifier: MIT
#include "common/option_values.hpp"

#include "common/number.hpp"
#include "common/points.hpp"

#include <submoments/schemes.hpp>
#include <submoments/masks.hpp>

namespace submoments_cli {
namespace {

std::string_view without_blanks(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

}  // namespace

bool parse_option_number(std::string_view option, std::string_view text, mpq_class& value, std::string& error) {
    const std::string_view body = without_blanks(text);
    parsed_number number = parse_number(body);
    if (number.error != number_error::none) {
        error = std::string(option) + ": " + number_problem(number.error, body);
        if (number.error == number_error::malformed) error += " (an integer, a decimal or a fraction)";
        return false;
    }
    value = std::move(number.value);
    return true;
}

bool parse_option_numbers(std::string_view option, std::string_view text, std::vector<mpq_class>& values,
                          std::string& error) {
    values.clear();
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string_view item =
            without_blanks(text.substr(start, comma == std::string_view::npos ? text.npos : comma - start));
        if (item.empty()) {
            error = std::string(option) + ": expected numbers separated by commas, got " + quoted(text);
            return false;
        }
        mpq_class value;
        if (!parse_option_number(option, item, value, error)) return false;
        values.push_back(std::move(value));
        if (comma == std::string_view::npos) return true;
        start = comma + 1;
    }
}

std::string builtin_scheme_names() {
    std::string names;
    submoments::for_each_scheme([&](auto tag) {
        names += (names.empty() ? "" : ", ") + std::string(decltype(tag)::name);
    });
    return names;
}

bool is_builtin_scheme(std::string_view name) {
    bool known = false;
    submoments::for_each_scheme([&](auto tag) { known = known || name == decltype(tag)::name; });
    return known;
}

std::string family_names() {
    std::string names;
    for (const auto& f : submoments::scheme_families())
        names += (names.empty() ? "" : ", ") + std::string(f.name);
    return names;
}

}  // namespace submoments_cli
