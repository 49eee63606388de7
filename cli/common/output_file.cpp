// SPDX-License-Identifier: MIT
#include "common/output_file.hpp"

#include "common/command_status.hpp"
#include "common/points.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace submoments_cli {

bool write_file(const std::string& path, const std::string& text, std::string& error) {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    bool written = file && std::fwrite(text.data(), 1, text.size(), file) == text.size();
    const int saved_errno = errno;
    if (file && std::fclose(file) != 0) written = false;
    if (!written) error = "cannot write " + quoted_path(path) + ": " + std::strerror(saved_errno ? saved_errno : errno);
    return written;
}

bool write_standard_output(const std::string& text, std::string& error) {
    if (std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0) return true;
    error = std::string("cannot write the output: ") + std::strerror(errno);
    return false;
}

int print_output(const std::string& text) {
    std::string error;
    if (write_standard_output(text, error)) return exit_ok;
    complain(error);
    return exit_output_failed;
}

}  // namespace submoments_cli
