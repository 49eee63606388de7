// SPDX-License-Identifier: MIT
// submoments-generate: solves the moment forms of subdivision schemes exactly (with the
// library's solver, solver/scheme.hpp), verifies them exactly, and writes them as C++ headers.

#include "emit.hpp"
#include "schemes.hpp"
#include "surfaces.hpp"

#include <submoments/masks.hpp>
#include <submoments/solver/scheme.hpp>
#include <submoments/version.hpp>

#include <algorithm>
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
    "usage: submoments-generate --out DIR [--tensors DIR] [--scheme NAME]... [--degree D] [--exact-degree E]\n"
    "       submoments-generate (--family NAME --tension W | --mask a0,..,am) --name NAME\n"
    "                           --namespace NS --out DIR [--tensors DIR] [--degree D] [--exact-degree E]\n"
    "       submoments-generate --surfaces DIR\n"
    "\n"
    "The first form writes the built-in schemes (all, or those named) and the registry\n"
    "builtin.hpp; the second one scheme of your own: DIR/NAME.hpp declares the scheme NS::NAME,\n"
    "which every evaluator takes like a built-in one, and DIR/NAME_exact.hpp its exact table\n"
    "(for mpq_class points). --tensors also writes the paper's per-facet tensors (test data).\n"
    "Degrees 0 .. D (default: each built-in scheme's own maximum; 2 for your own); the exact\n"
    "table and the tensors only to E <= D (default: D, or a built-in scheme's own), since\n"
    "exact tables grow fast with the degree. Every degree is solved and verified exactly.\n"
    "The third form writes the tables of the surface functions (include/submoments/tables/surfaces).\n"
    "Weights and tensions are integers or fractions such as -1/16.\n"
    "--help prints this text, --version the version.\n";

std::string family_names() {
    std::string names;
    for (const auto& f : submoments::scheme_families())
        names += (names.empty() ? "" : ", ") + std::string(f.name) + " (default " + std::string(f.tension) + ")";
    return names;
}

[[noreturn]] void fail(const std::string& message) {
    std::cerr << "submoments-generate: error: " << message << "\n";
    std::exit(1);
}

bool write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    return static_cast<bool>(out);
}

bool is_identifier(const std::string& s) {
    if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
    for (char c : s)
        if (!(c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) return false;
    return true;
}

bool is_namespace(const std::string& s) {
    std::size_t start = 0;
    while (true) {
        const auto sep = s.find("::", start);
        if (!is_identifier(s.substr(start, sep == std::string::npos ? std::string::npos : sep - start))) return false;
        if (sep == std::string::npos) return true;
        start = sep + 2;
    }
}

struct options {
    std::string out_dir, tensor_dir, mask_text, family, tension, name, space, surface_dir;
    std::vector<std::string> wanted;
    int degree = -1;
    int exact_degree = -1;
};

int parse_degree(const std::string& option, const std::string& d) {
    if (d.size() != 1 || d[0] < '0' || d[0] > '4') fail(option + " takes 0 to 4, not \"" + d + "\"");
    return d[0] - '0';
}

void check_degrees(const generator::scheme_spec& s) {
    if (s.exact_max_degree > s.max_degree)
        fail("--exact-degree " + std::to_string(s.exact_max_degree) + " is above the degree of " + s.name + ", " +
             std::to_string(s.max_degree));
}

/// Applies --degree and --exact-degree to a built-in scheme's own degrees.
void set_degrees(const options& o, generator::scheme_spec& s) {
    if (o.degree >= 0) {
        s.max_degree = o.degree;
        s.exact_max_degree = std::min(s.exact_max_degree, o.degree);
    }
    if (o.exact_degree >= 0) s.exact_max_degree = o.exact_degree;
}

options parse(int argc, char** argv) {
    options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) fail(arg + " needs a value\n" + usage);
            return argv[++i];
        };
        if (arg == "--out") o.out_dir = value();
        else if (arg == "--surfaces") o.surface_dir = value();
        else if (arg == "--tensors") o.tensor_dir = value();
        else if (arg == "--scheme") o.wanted.push_back(value());
        else if (arg == "--mask") o.mask_text = value();
        else if (arg == "--family") o.family = value();
        else if (arg == "--tension") o.tension = value();
        else if (arg == "--name") o.name = value();
        else if (arg == "--namespace") o.space = value();
        else if (arg == "--degree") o.degree = parse_degree(arg, value());
        else if (arg == "--exact-degree") o.exact_degree = parse_degree(arg, value());
        else if (arg == "--version") {
            std::cout << "submoments-generate " << SUBMOMENTS_VERSION_MAJOR << '.' << SUBMOMENTS_VERSION_MINOR << '.'
                      << SUBMOMENTS_VERSION_PATCH << "\n";
            std::exit(0);
        } else if (arg == "--help" || arg == "-h") {
            std::cout << usage << "Families: " << family_names() << ".\n";
            std::exit(0);
        } else fail("unknown option \"" + arg + "\"\n" + usage);
    }
    if (o.out_dir.empty() && o.surface_dir.empty()) fail(std::string("--out DIR is required\n") + usage);
    return o;
}

/// The one scheme of the second form, from --family/--tension or --mask.
generator::scheme_spec custom_scheme(const options& o) {
    if (o.name.empty()) fail("a scheme of your own needs --name");
    std::string stem = o.name;
    for (char& c : stem)
        if (c == '-') c = '_';
    if (!is_identifier(stem)) fail("--name \"" + o.name + "\" is not a C++ identifier (letters, digits, _ and -)");
    if (o.space.empty()) fail("a scheme of your own needs --namespace (e.g. --namespace my_schemes)");
    if (!is_namespace(o.space)) fail("--namespace \"" + o.space + "\" is not a C++ namespace name");
    if (!o.wanted.empty()) fail("--scheme names built-in schemes; it does not combine with --mask or --family");
    generator::scheme_spec s;
    s.stem = stem;
    s.name = o.name;
    s.space = o.space;
    s.max_degree = s.exact_max_degree = o.degree < 0 ? 2 : o.degree;
    if (o.exact_degree >= 0) s.exact_max_degree = o.exact_degree;
    check_degrees(s);
    if (!o.family.empty()) {
        if (!o.mask_text.empty()) fail("give --family and --tension, or --mask, not both");
        const submoments::scheme_family* family = submoments::find_family(o.family);
        if (!family) fail("unknown family \"" + o.family + "\"; the families are " + family_names());
        if (o.tension.empty()) fail("--family needs --tension (the default of " + o.family + " is " +
                                    std::string(family->tension) + ")");
        const auto omega = submoments::parse_rational(o.tension);
        if (!omega) fail("malformed tension \"" + o.tension + "\" (want an integer or a fraction like 1/16)");
        s.tension = omega->get_str();
        s.mask = family->mask(*omega);
        s.description = "The " + o.family + " scheme";
    } else {
        if (!o.tension.empty()) fail("--tension goes with --family");
        const auto mask = submoments::parse_mask(o.mask_text);
        if (!mask)
            fail("scheme " + o.name + ": malformed mask \"" + o.mask_text + "\": " + std::string(mask.message()) +
                 " (want rationals like 1/4,3/4,3/4,1/4)");
        s.mask = *mask;
        s.description = "A scheme of its own";
    }
    const auto checked = submoments::checked_mask(s.mask);
    if (!checked) fail("scheme " + o.name + ": not a valid binary scheme: " + std::string(checked.message()));
    return s;
}

void write(const std::string& dir, const std::string& file, const std::string& text) {
    std::error_code ignored;
    std::filesystem::create_directories(dir, ignored);
    if (!write_file(dir + "/" + file, text)) fail("cannot write " + dir + "/" + file);
}

}  // namespace

int main(int argc, char** argv) {
    const options o = parse(argc, argv);
    if (!o.surface_dir.empty()) {
        const auto start = std::chrono::steady_clock::now();
        try {
            for (const auto& table : generator::surface_tables()) write(o.surface_dir, table.file, table.text);
        } catch (const std::exception& e) {
            fail(e.what());
        }
        std::printf("surface tables %.3f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        return 0;
    }
    const bool own = !o.mask_text.empty() || !o.family.empty() || !o.name.empty();

    std::vector<generator::scheme_spec> schemes;
    const std::vector<generator::scheme_spec> builtin = generator::builtin_schemes();
    if (own) {
        schemes.push_back(custom_scheme(o));
    } else {
        for (const auto& w : o.wanted) {
            bool known = false;
            for (const auto& s : builtin) known = known || s.stem == w || s.name == w;
            if (!known) fail("unknown scheme \"" + w + "\"");
        }
        for (auto s : builtin) {
            bool take = o.wanted.empty();
            for (const auto& w : o.wanted) take = take || w == s.stem || w == s.name;
            set_degrees(o, s);
            check_degrees(s);
            if (take) schemes.push_back(s);
        }
    }

    const auto start = std::chrono::steady_clock::now();
    for (const auto& scheme : schemes) {
        std::string error;
        const auto solved = submoments::solver::solve_scheme_forms(scheme.mask, scheme.max_degree, error);
        if (!solved) fail("scheme " + scheme.name + ", " + error);
        for (const auto& f : solved->forms) {
            std::printf("%-20s d=%d  unknowns %5zu  denominators: tensor %4zu digits, global form %4zu  %8.3f s\n",
                        scheme.stem.c_str(), f.degree, f.unknowns, mpz_sizeinbase(f.tensor.denominator.get_mpz_t(), 10),
                        mpz_sizeinbase(f.moment_denominator.get_mpz_t(), 10), f.seconds);
        }
        std::fflush(stdout);
        write(o.out_dir, scheme.stem + ".hpp", generator::tag_header(scheme, *solved));
        write(o.out_dir, scheme.stem + "_exact.hpp", generator::exact_header(scheme, *solved));
        if (!o.tensor_dir.empty()) write(o.tensor_dir, scheme.stem + "_tensor.hpp", generator::tensor_header(scheme, *solved));
    }
    if (!own) {
        write(o.out_dir, "builtin.hpp", generator::registry_header(builtin));
        write(o.out_dir, "builtin_exact.hpp", generator::exact_registry_header(builtin));
        if (!o.tensor_dir.empty()) write(o.tensor_dir, "tensors.hpp", generator::tensor_registry_header(builtin));
    }
    std::printf("total %.3f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return 0;
}
