// SPDX-License-Identifier: MIT
#include "common/arguments.hpp"

#include "common/points.hpp"

namespace submoments_cli {

bool argument_reader::next(std::string& error) {
    while (next_ < argc_) {
        std::string word = argv_[next_++];
        if (!only_operands_ && word == "--") {
            only_operands_ = true;
            continue;
        }
        if (only_operands_ || word.size() < 2 || word[0] != '-') {
            // An empty FILE would read as "none given", the default curve.
            if (word.empty()) {
                error = "an empty FILE argument: give a point file, or - for standard input";
                return false;
            }
            if (file_given_) {
                error = "more than one input file: " + quoted_path(file_) + " and " + quoted_path(word);
                return false;
            }
            file_ = word;
            file_given_ = true;
            continue;
        }
        has_attached_value_ = false;
        attached_value_.clear();
        if (const auto eq = word.find('='); word.rfind("--", 0) == 0 && eq != std::string::npos) {
            attached_value_ = word.substr(eq + 1);
            word.resize(eq);
            has_attached_value_ = true;
        }
        option_ = word;
        return true;
    }
    return false;
}

bool argument_reader::value(std::string& value, std::string& error) {
    if (has_attached_value_) {
        value = attached_value_;
        return true;
    }
    if (next_ >= argc_) {
        error = option_ + " needs a value";
        return false;
    }
    value = argv_[next_++];
    return true;
}

bool argument_reader::file_name(std::string& name, std::string& error) {
    std::string given;
    if (!value(given, error)) return false;
    if (given.empty()) {
        error = option_ + " needs a file name";
        return false;
    }
    name = given;
    return true;
}

bool argument_reader::no_value(std::string& error) const {
    if (has_attached_value_) error = option_ + " takes no value";
    return !has_attached_value_;
}

}  // namespace submoments_cli
