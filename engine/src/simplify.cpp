// SPDX-License-Identifier: MIT
#include "meshdiff/engine/simplify.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "meshdiff/errors.h"
#include "meshdiff/version.h"

namespace meshdiff::engine {

using json = nlohmann::ordered_json;

TargetSpec parse_max_error(std::string_view text)
{
    TargetSpec t;
    t.kind = SimplifyTarget::Kind::MaxError;
    std::string number(text);
    constexpr std::string_view suffix = "%diag";
    if (number.size() > suffix.size() &&
        number.compare(number.size() - suffix.size(), suffix.size(), suffix) == 0) {
        number.resize(number.size() - suffix.size());
        t.percent_of_diagonal = true;
    }
    std::size_t used = 0;
    try {
        t.value = std::stod(number, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != number.size()) {
        throw ParamError("--max-error '" + std::string(text) +
                         "': expected a length in mesh units or a percentage such as 0.5%diag");
    }
    return t;
}

SimplifyTarget resolve_target(const TargetSpec& spec, const TriangleMesh& input)
{
    SimplifyTarget t{spec.kind, spec.value};
    if (!std::isfinite(spec.value)) {
        throw ParamError("the simplification target must be finite");
    }
    switch (spec.kind) {
        case SimplifyTarget::Kind::FaceCount:
            if (spec.value < 1) {
                throw ParamError("--faces must be at least 1");
            }
            break;
        case SimplifyTarget::Kind::Ratio:
            if (!(spec.value > 0 && spec.value <= 1)) {
                throw ParamError("--ratio must be in (0, 1]");
            }
            break;
        case SimplifyTarget::Kind::MaxError:
            if (spec.value < 0) {
                throw ParamError("--max-error must be >= 0");
            }
            if (spec.percent_of_diagonal) {
                t.value = spec.value / 100.0 * bounding_box(input).diagonal();
            }
            break;
    }
    return t;
}

namespace {

json target_json(const TargetSpec& spec, const SimplifyTarget& t, std::size_t input_faces)
{
    json j;
    switch (t.kind) {
        case SimplifyTarget::Kind::FaceCount:
            j["faces"] = t.faces_for(input_faces);
            break;
        case SimplifyTarget::Kind::Ratio:
            j["ratio"] = t.value;
            j["faces"] = t.faces_for(input_faces);
            break;
        case SimplifyTarget::Kind::MaxError:
            j["max_error"] = t.value;
            if (spec.percent_of_diagonal) {
                j["max_error_pct_diag"] = spec.value;
            }
            break;
    }
    return j;
}

}  // namespace

void check_target_supported(const TargetSupport& support, const SimplifyTarget& target)
{
    if (target.kind == SimplifyTarget::Kind::MaxError &&
        support.max_error == TargetSupport::ErrorBound::Unsupported) {
        throw ParamError("cannot aim at a max error: it declares face and ratio targets only" +
                         (support.note.empty() ? std::string() : " (" + support.note + ")") +
                         "; give --faces or --ratio");
    }
    if (target.kind != SimplifyTarget::Kind::MaxError && !support.faces) {
        throw ParamError("cannot aim at a face count: it declares max-error targets only" +
                         (support.note.empty() ? std::string() : " (" + support.note + ")") +
                         "; give --max-error");
    }
}

SimplifyRun run_simplify(Registry& registry, const TriangleMesh& input, std::string_view input_name,
                         std::string_view method, const TargetSpec& target,
                         const ParamOverrides& overrides, Progress& progress)
{
    const ComponentInfo& info = registry.find(ComponentKind::Simplifier, method);
    const ParamSet params = Registry::params_for(info, overrides);
    const SimplifyTarget t = resolve_target(target, input);
    const Simplifier& simplifier = registry.simplifier(info);
    SimplifyRun run;
    const auto start = std::chrono::steady_clock::now();
    // The simplifier's own stages nest inside this one.
    const std::string stage = "simplifying with " + info.display_name;
    progress.check(0.0, stage);
    run.result = Registry::invoke(info, [&] {
        check_target_supported(simplifier.target_support(params), t);
        SimplifyResult r = simplifier.simplify(input, t, params, progress);
        check_mesh(r.mesh, info.id + " output");
        if (r.vertex_origin.size() != r.mesh.n_vertices()) {
            throw InvalidInputError("returned " + std::to_string(r.vertex_origin.size()) +
                                    " vertex origins for " + std::to_string(r.mesh.n_vertices()) +
                                    " vertices");
        }
        return r;
    });
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.check(1.0, stage);

    const SimplifyResult& r = run.result;
    json s;
    s["tool"] = {{"name", "meshdiff"}, {"version", version()}};
    s["method"] = info.id;
    json p = json::object();
    for (const auto& [key, value] : params.values()) {
        p[key] = format_param(value);
    }
    s["params"] = p;
    s["input"] = {{"path", std::string(input_name)},
                  {"vertices", input.n_vertices()},
                  {"faces", input.n_faces()}};
    s["target"] = target_json(target, t, input.n_faces());
    s["output"] = {{"vertices", r.mesh.n_vertices()}, {"faces", r.mesh.n_faces()}};
    s["reported_error"] = r.reported_error;
    s["compressed_bytes"] = r.compressed_bytes;
    json scalars = json::object();
    for (const auto& [k, v] : r.scalars) {
        scalars[k] = v;
    }
    s["scalars"] = scalars;
    s["time_s"] = run.seconds;
    s["warnings"] = r.warnings;
    run.summary = std::move(s);
    return run;
}

std::string format_simplify_line(const json& s)
{
    std::ostringstream o;
    o << s["method"].get<std::string>() << ": " << s["input"]["faces"].get<std::size_t>() << " -> "
      << s["output"]["faces"].get<std::size_t>() << " faces in " << s["time_s"].get<double>()
      << " s, reported error " << s["reported_error"].get<double>();
    if (s["compressed_bytes"].get<std::uint64_t>() > 0) {
        o << ", " << s["compressed_bytes"].get<std::uint64_t>() << " bytes compressed";
    }
    return o.str();
}

}  // namespace meshdiff::engine
