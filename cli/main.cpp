// SPDX-License-Identifier: MIT
// The submoments command: `submoments [options] [FILE]` the moments of curves (moments/),
// `submoments trace` the moments as a family's tension varies (trace/), `submoments edit` a
// moment-preserving edit (edit/), `submoments surface` the body enclosed by a subdivision surface
// (surface/); common/ is what they share: reading points and options, printing, pictures.

#include "edit/edit_command.hpp"
#include "moments/moments_command.hpp"
#include "surface/surface_command.hpp"
#include "trace/trace_command.hpp"

#include <cstring>

int main(int argc, char** argv) {
    using namespace submoments_cli;
    if (argc > 1 && std::strcmp(argv[1], "trace") == 0) return trace_command(argc - 1, argv + 1);
    if (argc > 1 && std::strcmp(argv[1], "edit") == 0) return edit_command(argc - 1, argv + 1);
    if (argc > 1 && std::strcmp(argv[1], "surface") == 0) return surface_command(argc - 1, argv + 1);
    return moments_command(argc, argv);
}
