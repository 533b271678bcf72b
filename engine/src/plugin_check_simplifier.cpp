// SPDX-License-Identifier: MIT
// The contract kit's checks of a simplifier (see plugin_check.h).
#include <cmath>
#include <cstdio>

#include "meshdiff/engine/simplify.h"
#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"
#include "meshdiff/simplifier.h"
#include "meshdiff/triangle_bvh.h"
#include "plugin_check_detail.h"

namespace meshdiff::engine::check {

namespace {

// The kit's input: a sphere with small bumps, so that no collapse is free and a tiny error bound
// keeps every face.
TriangleMesh simplifier_input(int subdivisions)
{
    TriangleMesh m = kit_sphere(subdivisions);
    for (Vec3& p : m.positions) {
        p = (1 + 0.01 * std::sin(9 * p.x + 1) * std::sin(7 * p.y + 2) * std::sin(5 * p.z)) * p;
    }
    return m;
}

// What is wrong with an output, or "": core's mesh invariants (indices in range, finite
// coordinates), then what a simplifier owes beyond them.
std::string output_problem(const TriangleMesh& input, const SimplifyResult& r)
{
    const TriangleMesh& m = r.mesh;
    try {
        check_mesh(m, "the output");
    } catch (const InvalidInputError& e) {
        return e.what();
    }
    for (std::size_t f = 0; f < m.n_faces(); ++f) {
        const Face& t = m.faces[f];
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            return "output face " + std::to_string(f) + " repeats a corner";
        }
    }
    if (!r.vertex_origin.empty()) {
        if (r.vertex_origin.size() != m.n_vertices()) {
            return "vertex_origin has " + std::to_string(r.vertex_origin.size()) + " entries for " +
                   std::to_string(m.n_vertices()) + " vertices";
        }
        for (std::uint32_t o : r.vertex_origin) {
            if (o >= input.n_vertices()) {
                return "vertex_origin names input vertex " + std::to_string(o) + " of " +
                       std::to_string(input.n_vertices());
            }
        }
    }
    if (!(r.reported_error >= 0)) {
        return "reported_error is negative or NaN";
    }
    return {};
}

// max over the vertices of `from` of the exact distance to the surface `to`: a lower bound of
// the one-sided Hausdorff distance, independent of the plugin.
double vertex_distance(const TriangleMesh& from, const TriangleMesh& to)
{
    const TriangleBvh bvh(to);
    const ClosestPoints cps = bvh.closest_all(from.positions, 0);
    double d = 0;
    for (const ClosestPoint& c : cps) {
        d = std::max(d, c.distance);
    }
    return d;
}

// A target kind the method does not declare: the engine must refuse it.
Verdict refusal(const TargetSupport& support, const SimplifyTarget& target)
{
    try {
        check_target_supported(support, target);
    } catch (const ParamError& e) {
        return ok(std::string("refused by the engine: ") + e.what());
    }
    return bad("declared unsupported, yet not refused");
}

}  // namespace

void check_simplifier(Registry& reg, const ComponentInfo& info, const PluginCheckOptions& options,
                      Recorder& rec)
{
    const Simplifier& simplifier = reg.simplifier(info);
    const ParamSet params = Registry::params_for(info, {});
    const TriangleMesh input = simplifier_input(5);
    const TriangleMesh pristine = input;
    const double diag = bounding_box(input).diagonal();
    auto run = [&](const TriangleMesh& in, SimplifyTarget t, Progress& p) {
        return Registry::invoke(info, [&] { return simplifier.simplify(in, t, params, p); });
    };

    TargetSupport support;
    rec.check("target support declared", [&] {
        support = Registry::invoke(info, [&] { return simplifier.target_support(params); });
        if (!(support.face_tolerance >= 0) || !(support.error_tolerance >= 0)) {
            return bad("a tolerance is negative or NaN");
        }
        if (!support.faces && support.max_error == TargetSupport::ErrorBound::Unsupported) {
            return bad("supports no target kind at all");
        }
        const char* bound[] = {"none", "its reported error", "the vertex distance both ways"};
        char buf[200];
        std::snprintf(buf, sizeof buf, "faces %s (tolerance %g), max error bounds %s%s%s",
                      support.faces ? "yes" : "no", support.face_tolerance,
                      bound[static_cast<int>(support.max_error)], support.note.empty() ? "" : "; ",
                      support.note.c_str());
        return ok(buf);
    });

    SimplifyResult ratio_run;
    bool have_ratio = false;
    for (const auto& [kind, value, label] :
         {std::tuple{SimplifyTarget::Kind::FaceCount, 2048.0, "face count 2048 (10 %)"},
          std::tuple{SimplifyTarget::Kind::Ratio, 0.25, "ratio 0.25"}}) {
        const SimplifyTarget t{kind, value};
        rec.check(std::string("target ") + label + " honoured or refused", [&, t] {
            if (!support.faces) {
                return refusal(support, t);
            }
            const SimplifyResult r = run(input, t, Progress::none());
            if (const std::string p = output_problem(input, r); !p.empty()) {
                return bad(p);
            }
            if (t.kind == SimplifyTarget::Kind::Ratio) {
                ratio_run = r;
                have_ratio = true;
            }
            const double want = static_cast<double>(t.faces_for(input.n_faces()));
            const double got = static_cast<double>(r.mesh.n_faces());
            char buf[200];
            std::snprintf(buf, sizeof buf, "%zu faces for a target of %.0f (declared ±%g %%)",
                          r.mesh.n_faces(), want, 100 * support.face_tolerance);
            if (std::abs(got - want) > support.face_tolerance * want) {
                return bad(buf);
            }
            return ok(std::isinf(support.face_tolerance) ? std::string(buf) + "; " + support.note
                                                         : std::string(buf));
        });
    }

    rec.check("max-error target honoured or refused", [&] {
        const SimplifyTarget tiny{SimplifyTarget::Kind::MaxError, 1e-7 * diag};
        if (support.max_error == TargetSupport::ErrorBound::Unsupported) {
            return refusal(support, tiny);
        }
        // A bound far below every collapse's error keeps the mesh: a method that ignores the
        // bound simplifies anyway.
        const SimplifyResult kept = run(input, tiny, Progress::none());
        if (const std::string p = output_problem(input, kept); !p.empty()) {
            return bad(p);
        }
        if (kept.mesh.n_faces() < 0.9 * static_cast<double>(input.n_faces())) {
            return bad("a bound of 1e-7 x diagonal left " + std::to_string(kept.mesh.n_faces()) +
                       " of " + std::to_string(input.n_faces()) + " faces: the bound is ignored");
        }
        const double bound = 0.02 * diag;
        const SimplifyResult r =
            run(input, SimplifyTarget{SimplifyTarget::Kind::MaxError, bound}, Progress::none());
        if (const std::string p = output_problem(input, r); !p.empty()) {
            return bad(p);
        }
        // A decimator given room removes faces; a coder (infinite face tolerance) keeps them.
        if (std::isfinite(support.face_tolerance) && r.mesh.n_faces() >= input.n_faces()) {
            return bad("a bound of 0.02 x diagonal removed no face");
        }
        const bool hausdorff = support.max_error == TargetSupport::ErrorBound::VertexDistance;
        const double err =
            hausdorff ? std::max(vertex_distance(input, r.mesh), vertex_distance(r.mesh, input))
                      : r.reported_error;
        char buf[220];
        std::snprintf(buf, sizeof buf, "%s %.4g for a bound of %.4g (declared +%g %%), %zu faces",
                      hausdorff ? "measured vertex distance" : "reported error", err, bound,
                      100 * support.error_tolerance, r.mesh.n_faces());
        return err <= (1 + support.error_tolerance) * bound ? ok(buf) : bad(buf);
    });

    rec.check("the input is not changed", [&] {
        return same_mesh(input, pristine) ? ok() : bad("the input mesh was modified");
    });

    rec.check("same output twice", [&] {
        if (!have_ratio) {
            return skip("no ratio run to repeat");
        }
        const SimplifyResult again =
            run(input, SimplifyTarget{SimplifyTarget::Kind::Ratio, 0.25}, Progress::none());
        return same_mesh(again.mesh, ratio_run.mesh) &&
                       again.vertex_origin == ratio_run.vertex_origin
                   ? ok()
                   : bad("a second run gave another mesh");
    });

    if (options.large) {
        const TriangleMesh big = simplifier_input(6);
        const SimplifyTarget t = support.faces
                                     ? SimplifyTarget{SimplifyTarget::Kind::Ratio, 0.1}
                                     : SimplifyTarget{SimplifyTarget::Kind::MaxError, 0.02 * diag};
        check_progress_and_cancel(rec, [&](Progress& p) { (void)run(big, t, p); });
    }
}

}  // namespace meshdiff::engine::check
