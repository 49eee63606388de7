// SPDX-License-Identifier: MIT
#pragma once
// The words of a command line, read the same way by the command and its subcommands: options
// ("--name value", "--name=value", "-h") and at most one operand, the point file (any word not
// starting with '-', "-" itself for standard input, and every word after "--").

#include <string>

namespace submoments_cli {

class argument_reader {
public:
    /// Reads argv[1 .. argc).
    argument_reader(int argc, char** argv) : argc_(argc), argv_(argv) {}

    /// Moves to the next option, taking the operands on the way as the point file. False at
    /// the end (`error` untouched) or for a second or an empty point file (`error` says which).
    bool next(std::string& error);
    /// The current option's name, without "=value".
    const std::string& option() const { return option_; }
    /// The current option's value, after '=' or the next word; false with "NAME needs a value".
    bool value(std::string& value, std::string& error);
    /// The current option's value as a file name: value(), and false with "NAME needs a file
    /// name" when it is empty.
    bool file_name(std::string& name, std::string& error);
    /// False with "NAME takes no value" when the option was given one after '='.
    bool no_value(std::string& error) const;

    /// The point file: whether one was given, and its name.
    bool file_given() const { return file_given_; }
    const std::string& file() const { return file_; }

private:
    int argc_;
    char** argv_;
    int next_ = 1;
    bool only_operands_ = false;
    std::string option_;
    std::string attached_value_;
    bool has_attached_value_ = false;
    bool file_given_ = false;
    std::string file_;
};

}  // namespace submoments_cli
