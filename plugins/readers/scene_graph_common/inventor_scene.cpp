// SPDX-License-Identifier: MIT
#include "inventor_scene.h"

#include <string>
#include <string_view>

#include "scene_mesh.h"

namespace meshdiff::inventor {
namespace {

using scene::Field;
using scene::Matrix4;
using scene::Node;

// What a Separator saves and restores.
struct State
{
    Matrix4 matrix = Matrix4::identity();
    const Node* coords = nullptr;
    const Field* points = nullptr;
    bool clockwise = false;
};

bool is_separator(std::string_view type)
{
    return type == "Separator" || type == "WWWAnchor" || type == "Selection" ||
           type == "Annotation" || type == "LOD" || type == "LevelOfDetail";
}

class Walker
{
public:
    Walker(const scene::Scene& scene, std::size_t bytes, const InventorSettings& settings,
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
        State state;
        // Top-level nodes share one state, as if under one root Separator.
        for (const Node* n : scene_.roots) {
            walk(*n, state);
        }
        return out_.finish(scene_.last_line);
    }

private:
    void children(const Node& n, State& state)
    {
        for (const Node* c : n.children) {
            walk(*c, state);
        }
    }

    // Depth is bounded by the parser (Node::height), so recursion here is safe.
    void walk(const Node& n, State& state)
    {
        out_.visit(n);
        if ((++visits_ & 1023) == 0) {
            progress_.check(0.5, "building the Inventor mesh");
        }
        const std::string_view t = n.type;
        if (is_separator(t)) {
            State saved = state;
            if (t == "LOD" || t == "LevelOfDetail") {
                // The first child is the most detailed level.
                if (!n.children.empty()) {
                    walk(*n.children.front(), saved);
                }
            } else {
                children(n, saved);
            }
        } else if (t == "TransformSeparator") {
            const Matrix4 saved = state.matrix;
            children(n, state);
            state.matrix = saved;
        } else if (t == "Switch") {
            const double which = scene::number_field(source_, n, "whichChild", -1);
            if (which == -3) {
                children(n, state);
            } else if (which >= 0 && which < static_cast<double>(n.children.size())) {
                walk(*n.children[static_cast<std::size_t>(which)], state);
            }
        } else if (t == "Transform") {
            const double* r = scene::fixed_numbers(source_, n, "rotation", 4);
            const double* so = scene::fixed_numbers(source_, n, "scaleOrientation", 4);
            const Vec3 z_axis{0, 0, 1};
            transform(state, scene::transform_matrix(
                                 scene::vec3_field(source_, n, "translation", {}),
                                 r ? Vec3{r[0], r[1], r[2]} : z_axis, r ? r[3] : 0,
                                 scene::vec3_field(source_, n, "scaleFactor", {1, 1, 1}),
                                 so ? Vec3{so[0], so[1], so[2]} : z_axis, so ? so[3] : 0,
                                 scene::vec3_field(source_, n, "center", {})));
        } else if (t == "Translation") {
            transform(state,
                      Matrix4::translation(scene::vec3_field(source_, n, "translation", {})));
        } else if (t == "Rotation") {
            transform(state, scene::rotation_field(source_, n, "rotation"));
        } else if (t == "RotationXYZ") {
            const std::string_view axis = scene::word_field(source_, n, "axis", "X");
            const double angle = scene::number_field(source_, n, "angle", 0);
            const Vec3 a = axis == "Z"   ? Vec3{0, 0, 1}
                           : axis == "Y" ? Vec3{0, 1, 0}
                                         : Vec3{1, 0, 0};
            transform(state, Matrix4::rotation(a, angle));
        } else if (t == "Scale") {
            transform(state,
                      Matrix4::scaling(scene::vec3_field(source_, n, "scaleFactor", {1, 1, 1})));
        } else if (t == "MatrixTransform") {
            if (const double* m = scene::fixed_numbers(source_, n, "matrix", 16)) {
                // Inventor writes the matrix for row vectors (p' = p M): transpose it.
                Matrix4 c;
                for (int i = 0; i < 4; ++i) {
                    for (int j = 0; j < 4; ++j) {
                        c.m[i][j] = m[j * 4 + i];
                    }
                }
                transform(state, c);
            }
        } else if (t == "ResetTransform") {
            state.matrix = Matrix4::identity();
        } else if (t == "Coordinate3") {
            state.coords = &n;
            state.points = n.field("point");
        } else if (t == "VertexProperty") {
            state.coords = &n;
            state.points = n.field("vertex");
        } else if (t == "ShapeHints") {
            const std::string_view order = scene::word_field(source_, n, "vertexOrdering", "");
            if (!order.empty()) {
                state.clockwise = order == "CLOCKWISE";
            }
        } else if (t == "IndexedFaceSet") {
            face_set(n, state);
        } else if (t == "File" || t == "WWWInline") {
            // External files are not opened: a reader sees only its own bytes.
        } else {
            // Group and unknown nodes: children share the caller's state.
            children(n, state);
        }
    }

    void transform(State& state, const Matrix4& local)
    {
        if (settings_.apply_transforms) {
            state.matrix = state.matrix * local;
        }
    }

    void face_set(const Node& n, const State& state)
    {
        const Field* index = n.field("coordIndex");
        if (!index || (index->value.numbers.empty() && index->value.words.empty() &&
                       index->value.nodes.empty())) {
            return;
        }
        const Node* coords = state.coords;
        const Field* points = state.points;
        if (const Node* vp = n.node_field("vertexProperty")) {
            coords = vp;
            points = vp->field("vertex");
        }
        if (!coords) {
            scene::invalid_input(source_, index->line,
                                 "IndexedFaceSet has a coordIndex but no Coordinate3 or "
                                 "VertexProperty before it");
        }
        const bool reverse = state.clockwise != (state.matrix.determinant3() < 0);
        out_.polygons(*index, out_.vertices(*coords, points, state.matrix), reverse);
    }

    const scene::Scene& scene_;
    const std::string& source_;
    scene::MeshBuilder out_;
    const InventorSettings& settings_;
    Progress& progress_;
    std::size_t visits_ = 0;
};

}  // namespace

TriangleMesh build_mesh(const scene::Scene& scene, std::size_t input_bytes,
                        const InventorSettings& settings, Progress& progress)
{
    return Walker(scene, input_bytes, settings, progress).run();
}

}  // namespace meshdiff::inventor
