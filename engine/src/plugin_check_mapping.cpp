// SPDX-License-Identifier: MIT
// The contract kit's checks of a visual mapping (see plugin_check.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "meshdiff/geometry.h"
#include "meshdiff/mapping.h"
#include "meshdiff/stats.h"
#include "plugin_check_detail.h"

namespace meshdiff::engine::check {

namespace {

bool in_unit_range(const Rgba& c)
{
    for (float x : {c.r, c.g, c.b, c.a}) {
        if (!(x >= 0 && x <= 1)) {
            return false;
        }
    }
    return true;
}

bool same_output(const MappingOutput& a, const MappingOutput& b)
{
    return a.colors == b.colors && a.ramp == b.ramp && a.range.lo == b.range.lo &&
           a.range.hi == b.range.hi && a.geometry.positions.size() == b.geometry.positions.size() &&
           a.geometry.faces == b.geometry.faces && a.reveal == b.reveal;
}

}  // namespace

void check_mapping(Registry& reg, const ComponentInfo& info, const PluginCheckOptions&,
                   Recorder& rec)
{
    const Mapping& mapping = reg.mapping(info);
    const ParamSet params = Registry::params_for(info, {});
    const TriangleMesh mesh = kit_sphere(3);
    const TriangleMesh other = kit_bumpy(32, 16, 0.05);
    const std::size_t n = mesh.n_vertices();
    // A signed field over the vertices with the special values of DESIGN §3 at fixed places:
    // vertex 0 NaN, 1 +inf, 2 and 3 beyond the paper's MAX on either side.
    ScalarField field;
    field.name = "kit_field";
    field.label = "kit field";
    field.kind = FieldKind::Signed;
    field.unit = "length";
    field.values.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        field.values[i] = std::sin(0.37 * static_cast<double>(i)) * 0.01;
    }
    field.values[0] = std::numeric_limits<double>::quiet_NaN();
    field.values[1] = std::numeric_limits<double>::infinity();
    field.values[2] = 10 * default_overflow_threshold;
    field.values[3] = -10 * default_overflow_threshold;
    const std::vector<Vec3> normals = vertex_normals(mesh);
    // Comparison pairs of every vertex on itself: the corner of a face that holds it.
    std::vector<ClosestPoint> pairs(n);
    for (std::uint32_t f = 0; f < mesh.n_faces(); ++f) {
        for (int k = 0; k < 3; ++k) {
            ClosestPoint& p = pairs[mesh.faces[f][k]];
            p.distance = 0;
            p.face = f;
            p.bary = {k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
        }
    }
    const MappingInput input{mesh, field, &normals, &other, pairs};
    auto run = [&] { return Registry::invoke(info, [&] { return mapping.map(input, params); }); };

    MappingOutput out;
    bool have = false;
    rec.check("colours finite, in [0, 1] and one per vertex", [&] {
        out = run();
        have = true;
        if (!out.colors.empty() && out.colors.size() != n) {
            return bad(std::to_string(out.colors.size()) + " colours for " + std::to_string(n) +
                       " vertices");
        }
        for (std::size_t i = 0; i < out.colors.size(); ++i) {
            if (!in_unit_range(out.colors[i])) {
                return bad("vertex " + std::to_string(i) + ": a channel outside [0, 1] or NaN");
            }
        }
        for (const Rgba& c : out.ramp) {
            if (!in_unit_range(c)) {
                return bad("colour bar: a channel outside [0, 1] or NaN");
            }
        }
        for (const LegendEntry& e : out.legend) {
            if (!in_unit_range(e.color) || e.label.empty()) {
                return bad("legend entry '" + e.label + "': colour out of range or no label");
            }
        }
        if (!(out.range.lo <= out.range.hi) || !std::isfinite(out.range.lo) ||
            !std::isfinite(out.range.hi)) {
            return bad("range not finite or lo > hi");
        }
        if (!out.reveal.empty() && out.reveal.size() != n) {
            return bad("reveal has " + std::to_string(out.reveal.size()) + " values");
        }
        if (!out.blend_target.empty() && out.blend_target.size() != n) {
            return bad("blend_target has " + std::to_string(out.blend_target.size()) + " points");
        }
        for (const Face& f : out.geometry.faces) {
            for (std::uint32_t v : f) {
                if (v >= out.geometry.n_vertices()) {
                    return bad("geometry: face index out of range");
                }
            }
        }
        if (!out.geometry.colors.empty() &&
            out.geometry.colors.size() != out.geometry.n_vertices()) {
            return bad("geometry: colours not one per vertex");
        }
        return ok(std::to_string(out.colors.size()) + " colours, " +
                  std::to_string(out.legend.size()) + " legend entries");
    });

    rec.check("NaN and overflowed values drawn in legend colours of their own", [&] {
        if (!have) {
            return skip("the first run failed");
        }
        if (out.colors.empty()) {
            return skip("draws no per-vertex colours");
        }
        if (std::all_of(out.colors.begin(), out.colors.end(),
                        [&](const Rgba& c) { return c == out.colors.front(); })) {
            return skip("its colours do not depend on the field's values");
        }
        auto in_legend = [&](const Rgba& c) {
            for (const LegendEntry& e : out.legend) {
                if (e.color == c) {
                    return true;
                }
            }
            return false;
        };
        auto rgb = [](const Rgba& c) { return Rgba{c.r, c.g, c.b, 1}; };
        const Rgba nan_c = out.colors[0], inf_c = out.colors[1], hi = out.colors[2],
                   lo = out.colors[3];
        bool legend_ok = true;
        for (const Rgba& c : {nan_c, inf_c, hi, lo}) {
            legend_ok = legend_ok && (in_legend(c) || in_legend(rgb(c)));
        }
        if (!legend_ok) {
            return bad("a NaN, infinite or overflowed vertex has a colour no legend entry names");
        }
        if (rgb(nan_c) == rgb(hi)) {
            return bad("NaN and overflow share one colour");
        }
        for (std::size_t i = 4; i < out.colors.size(); ++i) {
            if (rgb(out.colors[i]) == rgb(nan_c) || rgb(out.colors[i]) == rgb(hi)) {
                return bad("the ordinary vertex " + std::to_string(i) +
                           " has the NaN or overflow colour");
            }
        }
        return ok();
    });

    rec.check("same output twice", [&] {
        if (!have) {
            return skip("the first run failed");
        }
        return same_output(out, run()) ? ok() : bad("a second run gave another output");
    });
}

}  // namespace meshdiff::engine::check
