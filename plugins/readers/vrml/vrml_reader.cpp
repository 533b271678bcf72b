// SPDX-License-Identifier: MIT
#include "vrml_reader.h"

#include <string>
#include <string_view>

#include "inventor_scene.h"
#include "scene_mesh.h"
#include "scene_parser.h"

namespace meshdiff::vrml {
namespace {

using scene::Field;
using scene::Matrix4;
using scene::Node;

class Walker
{
public:
    Walker(const scene::Scene& scene, std::size_t bytes, const VrmlSettings& settings,
           Progress& progress)
        : scene_(scene),
          source_(scene.source),
          out_(scene.source, bytes),
          settings_(settings),
          progress_(progress)
    {
    }

    TriangleMesh run()
    {
        for (const Node* n : scene_.roots) {
            walk(*n, Matrix4::identity());
        }
        return out_.finish(scene_.last_line);
    }

private:
    void walk_field(const Node& n, std::string_view field, const Matrix4& m)
    {
        if (const Field* f = n.field(field)) {
            for (const Node* c : f->value.nodes) {
                walk(*c, m);
            }
        }
    }

    //! The one node of an MFNode field chosen by index (Switch, LOD); none when out of range.
    void walk_choice(const Node& n, std::string_view field, double which, const Matrix4& m)
    {
        const Field* f = n.field(field);
        if (f && which >= 0 && which < static_cast<double>(f->value.nodes.size())) {
            walk(*f->value.nodes[static_cast<std::size_t>(which)], m);
        }
    }

    // Depth is bounded by the parser (Node::height), so recursion here is safe.
    void walk(const Node& n, const Matrix4& m)
    {
        out_.visit(n);
        if ((++visits_ & 1023) == 0) {
            progress_.check(0.5, "building the VRML mesh");
        }
        const std::string_view t = n.type;
        if (t == "Transform") {
            Matrix4 child = m;
            if (settings_.apply_transforms) {
                const double* r = scene::fixed_numbers(source_, n, "rotation", 4);
                const double* so = scene::fixed_numbers(source_, n, "scaleOrientation", 4);
                const Vec3 z{0, 0, 1};
                child =
                    m * scene::transform_matrix(scene::vec3_field(source_, n, "translation", {}),
                                                r ? Vec3{r[0], r[1], r[2]} : z, r ? r[3] : 0,
                                                scene::vec3_field(source_, n, "scale", {1, 1, 1}),
                                                so ? Vec3{so[0], so[1], so[2]} : z, so ? so[3] : 0,
                                                scene::vec3_field(source_, n, "center", {}));
            }
            walk_field(n, "children", child);
        } else if (t == "Switch") {
            const double which = scene::number_field(source_, n, "whichChoice", -1);
            walk_choice(n, n.field("choice") ? "choice" : "children", which, m);
        } else if (t == "LOD") {
            walk_choice(n, n.field("level") ? "level" : "children", 0, m);
        } else if (t == "Shape") {
            if (const Node* g = n.node_field("geometry")) {
                walk(*g, m);
            }
        } else if (t == "IndexedFaceSet") {
            face_set(n, m);
        } else if (t == "Inline" || t == "Script") {
            // Inline names another file; a Script's node fields are references (USE) to nodes
            // drawn elsewhere, not more geometry.
        } else {
            // Group, Anchor, Billboard, Collision (its proxy is never drawn) and unknown
            // grouping nodes such as PROTO instances.
            walk_field(n, "children", m);
        }
    }

    void face_set(const Node& n, const Matrix4& m)
    {
        const Field* index = n.field("coordIndex");
        if (!index || (index->value.numbers.empty() && index->value.words.empty() &&
                       index->value.nodes.empty())) {
            return;
        }
        const Node* coord = n.node_field("coord");
        if (!coord) {
            scene::invalid_input(source_, index->line,
                                 "IndexedFaceSet has a coordIndex but no coord Coordinate");
        }
        const std::string_view ccw = scene::word_field(source_, n, "ccw", "TRUE");
        if (ccw != "TRUE" && ccw != "FALSE") {
            scene::syntax_error(source_, n.field("ccw")->line,
                                "the field 'ccw' needs TRUE or FALSE, found '" +
                                    std::string(ccw.substr(0, 32)) + "'");
        }
        const bool reverse = (ccw == "FALSE") != (m.determinant3() < 0);
        out_.polygons(*index, out_.vertices(*coord, coord->field("point"), m), reverse);
    }

    const scene::Scene& scene_;
    const std::string& source_;
    scene::MeshBuilder out_;
    const VrmlSettings& settings_;
    Progress& progress_;
    std::size_t visits_ = 0;
};

std::string printable(std::string_view s)
{
    std::string out;
    for (char c : s.substr(0, 40)) {
        const auto u = static_cast<unsigned char>(c);
        out += (u < 32 || u > 126) ? '?' : c;
    }
    return out;
}

}  // namespace

TriangleMesh read_vrml(const ReadInput& input, const VrmlSettings& settings, Progress& progress)
{
    std::string_view bytes = input.bytes;
    // A UTF-8 byte order mark before the header is tolerated (some editors write one).
    if (bytes.starts_with("\xEF\xBB\xBF")) {
        bytes.remove_prefix(3);
    }
    if (bytes.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        scene::syntax_error(input.source, 1, "empty file; expected the header '#VRML V2.0 utf8'");
    }
    const std::string_view first = bytes.substr(0, bytes.find_first_of("\r\n"));
    if (first.starts_with("#VRML V1.0")) {
        progress.check(0, "parsing the VRML 1.0 file");
        const scene::Scene scene = scene::parse_scene(bytes, input.source);
        return inventor::build_mesh(
            scene, bytes.size(), inventor::InventorSettings{settings.apply_transforms}, progress);
    }
    if (!first.starts_with("#VRML V2.0 ") && first != "#VRML V2.0") {
        scene::syntax_error(input.source, 1,
                            "not a VRML 2.0 file: the first line must be '#VRML V2.0 utf8', "
                            "found '" +
                                printable(first) + "'");
    }
    progress.check(0, "parsing the VRML file");
    scene::ParseOptions options;
    options.vrml2_statements = true;
    const scene::Scene scene = scene::parse_scene(bytes, input.source, options);
    progress.check(0.5, "building the VRML mesh");
    return Walker(scene, bytes.size(), settings, progress).run();
}

}  // namespace meshdiff::vrml
