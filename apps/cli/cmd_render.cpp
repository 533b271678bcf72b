// SPDX-License-Identifier: MIT
// `meshdiff render MESH -o OUT.png`: one offscreen picture of a mesh or of a field on it.
#include <tuple>

#include "meshdiff/engine/render_picture.h"
#include "command.h"
#include "meshdiff/render/image.h"

namespace meshdiff::cli {

Command render_command()
{
    return {.name = "render",
            .synopsis = "render MESH -o OUT.png [options]",
            .summary = "offscreen picture of a mesh, or of a field on it with a colour bar",
            .examples =
                "  meshdiff render cow.off -o cow.png --shading wireframe-shaded\n"
                "  meshdiff render cow.off --field distance --from r.ply -o d.png\n",
            .n_args = 1,
            .args_text = "one MESH",
            .add_options =
                [](po::options_description& d) {
                    d.add_options()("output,o", po::value<std::string>(),
                                    "the picture to write: .png, or .jpg/.jpeg (JPEG, quality 92)")(
                        "field", po::value<std::string>(), "the per-vertex field to show")(
                        "from", po::value<std::string>(),
                        "the file holding --field (a compare --fields PLY)");
                    add_picture_options(d, "WxH of the picture (1024x768)");
                },
            .kinds =
                [](const Invocation&) {
                    return std::vector{ComponentKind::Reader, ComponentKind::Writer,
                                       ComponentKind::Mapping};
                },
            .run =
                [](Registry& reg, const Invocation& in, std::ostream& out) {
                    const auto output = string_option(in, "output");
                    if (!output) {
                        throw UsageError("render needs -o OUT.png");
                    }
                    engine::RenderSettings s;
                    s.mesh = in.args[0];
                    s.field = string_option(in, "field").value_or("");
                    s.from = string_option(in, "from").value_or("");
                    s.mapping = string_option(in, "mapping").value_or("");
                    s.overrides = in.overrides;
                    if (const auto view = view_option(in)) {
                        std::tie(s.azimuth, s.elevation) = *view;
                    }
                    if (const auto size = size_option(in)) {
                        std::tie(s.width, s.height) = *size;
                    }
                    if (const auto shading = shading_option(in)) {
                        s.shading = *shading;
                    }
                    std::vector<InputSource> inputs{{"MESH", in.args[0]}};
                    if (!s.from.empty()) {
                        inputs.push_back({"--from", s.from});
                    }
                    check_output_paths(inputs, {{"-o", *output}});
                    if (!render::Image::writable_extension(*output)) {
                        throw UsageError("-o " + *output +
                                         ": a picture is written as .png, .jpg or .jpeg");
                    }
                    s.output = *output;
                    engine::run_render(reg, s);
                    if (!in.quiet) {
                        out << "wrote " << s.output << "\n";
                    }
                    return 0;
                }};
}

}  // namespace meshdiff::cli
