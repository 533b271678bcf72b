// SPDX-License-Identifier: MIT
#include "inventor_reader.h"

#include <string>
#include <string_view>

#include "scene_parser.h"

namespace meshdiff::inventor {

TriangleMesh read_inventor(const ReadInput& input, const InventorSettings& settings,
                           Progress& progress)
{
    const std::string_view bytes = input.bytes;
    const std::string_view first = bytes.substr(0, bytes.find_first_of("\r\n"));
    if (bytes.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        scene::syntax_error(input.source, 1,
                            "empty file; expected the header '#Inventor V2.1 ascii'");
    }
    const bool inventor = first.starts_with("#Inventor V");
    const bool vrml1 = first.starts_with("#VRML V1.0 ascii");
    if (inventor && first.find("binary") != std::string_view::npos) {
        scene::syntax_error(input.source, 1, "binary Inventor is not supported (only ascii)");
    }
    if ((!inventor || first.find(" ascii") == std::string_view::npos) && !vrml1) {
        std::string shown;
        for (char c : first.substr(0, 40)) {
            const auto u = static_cast<unsigned char>(c);
            shown += (u < 32 || u > 126) ? '?' : c;
        }
        scene::syntax_error(input.source, 1,
                            "not an Open Inventor ascii file: the first line must be like "
                            "'#Inventor V2.1 ascii', found '" +
                                shown + "'");
    }
    progress.check(0, "parsing the Inventor file");
    const scene::Scene scene = scene::parse_scene(bytes, input.source);
    progress.check(0.5, "building the Inventor mesh");
    return build_mesh(scene, bytes.size(), settings, progress);
}

}  // namespace meshdiff::inventor
