// submoments-generate: solves the moment forms of subdivision schemes exactly,
// verifies them exactly, and writes them as C++ headers.

#include "emit.hpp"
#include "forms.hpp"
#include "schemes.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* usage =
    "usage: submoments-generate --out DIR [--scheme NAME]... [--degree D]\n"
    "       submoments-generate --out DIR --mask a0,..,am --name NAME [--tension T] [--degree D]\n"
    "Solves, verifies and writes NAME.hpp, NAME_exact.hpp and NAME_tensor.hpp for every scheme\n"
    "(default: all built-in ones) with degrees 0 .. D (default: each scheme's own maximum).\n";

[[noreturn]] void fail(const std::string& message) {
    std::cerr << "submoments-generate: error: " << message << "\n";
    std::exit(1);
}

std::string stem_of(std::string name) {
    for (char& c : name)
        if (c == '-') c = '_';
    return name;
}

bool write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
    std::string out_dir, mask_text, name, tension;
    std::vector<std::string> wanted;
    bool has_mask = false;
    int degree = -1;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) fail(arg + " needs a value\n" + usage);
            return argv[++i];
        };
        if (arg == "--out") out_dir = value();
        else if (arg == "--scheme") wanted.push_back(stem_of(value()));
        else if (arg == "--degree") {
            const std::string d = value();
            if (d.size() != 1 || d[0] < '0' || d[0] > '4') fail("--degree takes 0 to 4, not \"" + d + "\"");
            degree = d[0] - '0';
        } else if (arg == "--mask") {
            mask_text = value();
            has_mask = true;
        }
        else if (arg == "--name") name = stem_of(value());
        else if (arg == "--tension") tension = value();
        else if (arg == "--help" || arg == "-h") {
            std::cout << usage;
            return 0;
        } else fail("unknown option \"" + arg + "\"\n" + usage);
    }
    if (out_dir.empty()) fail(std::string("--out DIR is required\n") + usage);

    std::vector<generator::scheme_spec> schemes;
    if (has_mask) {
        if (name.empty()) fail("--mask needs --name");
        const auto mask = generator::parse_mask(mask_text);
        if (!mask) fail("scheme " + name + ": malformed mask \"" + mask_text + "\" (want rationals like 1/4,3/4,3/4,1/4)");
        const std::string problem = generator::mask_problem(*mask);
        if (!problem.empty()) fail("scheme " + name + ": not a valid binary scheme: " + problem);
        schemes.push_back({name, tension, *mask, degree < 0 ? 2 : degree});
    } else {
        for (auto& s : generator::builtin_schemes()) {
            bool take = wanted.empty();
            for (const auto& w : wanted) take = take || w == s.stem;
            if (take) schemes.push_back(s);
        }
        for (const auto& w : wanted) {
            bool known = false;
            for (const auto& s : schemes) known = known || s.stem == w;
            if (!known) fail("unknown scheme \"" + w + "\"");
        }
        if (degree >= 0)
            for (auto& s : schemes) s.max_degree = degree;
    }

    const auto start = std::chrono::steady_clock::now();
    for (const auto& scheme : schemes) {
        std::vector<generator::degree_forms> forms;
        try {
            for (int d = 0; d <= scheme.max_degree; ++d) {
                forms.push_back(generator::solve_degree(scheme, d));
                const auto& f = forms.back();
                std::printf("%-20s d=%d  unknowns %5zu  denominators: tensor %4zu digits, global form %4zu  %8.3f s\n",
                            scheme.stem.c_str(), d, f.unknowns, mpz_sizeinbase(f.tensor.denominator.get_mpz_t(), 10),
                            mpz_sizeinbase(f.moment_denominator.get_mpz_t(), 10), f.seconds);
                std::fflush(stdout);
            }
        } catch (const generator::generation_error& e) {
            fail(e.what());
        }
        const generator::scheme_headers h = generator::emit_headers(scheme, forms);
        std::error_code ignored;
        std::filesystem::create_directories(out_dir, ignored);
        const std::string base = out_dir + "/" + scheme.stem;
        if (!write_file(base + ".hpp", h.tables) || !write_file(base + "_exact.hpp", h.exact) ||
            !write_file(base + "_tensor.hpp", h.tensor))
            fail("cannot write " + base + "*.hpp");
    }
    std::printf("total %.3f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return 0;
}
