// SPDX-License-Identifier: MIT
#include "curvature_result.h"

#include <utility>

#include "meshdiff/correspondence.h"

namespace meshdiff::curvature {

namespace {

ScalarField vertex_field(std::string name, std::string label, FieldKind kind, std::string unit,
                         std::vector<double> values)
{
    return {.name = std::move(name),
            .label = std::move(label),
            .location = Location::Vertex,
            .side = Side::Base,
            .kind = kind,
            .unit = std::move(unit),
            .values = std::move(values)};
}

void add_counts(MetricResult& result, const std::string& prefix, const CurvatureFlags& flags,
                bool with_no_two_face_edge)
{
    auto add = [&](const char* reason, std::size_t n) {
        result.scalars.emplace_back(prefix + reason, static_cast<double>(n));
    };
    add("boundary", flags.boundary);
    add("non_manifold", flags.non_manifold);
    add("degenerate", flags.degenerate);
    add("unreferenced", flags.unreferenced);
    if (with_no_two_face_edge) {
        add("no_two_face_edge", flags.no_two_face_edge);
    }
    if (flags.degenerate_neighbour > 0) {
        add("degenerate_neighbour", flags.degenerate_neighbour);
    }
}

void add_warning(MetricResult& result, const std::string& mesh, const FieldNaming& naming,
                 const CurvatureFlags& flags)
{
    if (flags.undefined() == 0) {
        return;
    }
    std::string text = mesh + ": " + std::to_string(flags.undefined()) + " vertices have no " +
                       naming.metric + " (";
    std::string sep;
    auto part = [&](std::size_t n, const char* what) {
        if (n > 0) {
            text += sep + std::to_string(n) + " " + what;
            sep = ", ";
        }
    };
    part(flags.degenerate, "degenerate");
    part(flags.unreferenced, "unreferenced");
    part(flags.no_two_face_edge, "without a two-face edge");
    part(flags.degenerate_neighbour, "next to a zero-area face");
    result.warnings.push_back(text + "); they are NaN and counted as nonfinite");
}

}  // namespace

void append_paired_fields(MetricResult& result, const Comparison& cmp, const ParamSet& params,
                          Progress& progress, const FieldNaming& naming,
                          const std::vector<double>& base, const std::vector<double>& other,
                          const std::string& suffix)
{
    PairedValues paired = pair_values(cmp, base, other, params, progress);
    const FieldKind kind = naming.signed_values ? FieldKind::Signed : FieldKind::Magnitude;
    const bool signed_difference = params.get<std::string>("difference") == "signed";
    result.fields.push_back(
        {vertex_field(naming.metric + "_base" + suffix, naming.title + " of BASE", kind,
                      naming.unit, std::move(paired.base)),
         naming.key_prefix + "base" + suffix});
    result.fields.push_back({vertex_field(naming.metric + "_other" + suffix,
                                          naming.title + " of OTHER at the comparison point", kind,
                                          naming.unit, std::move(paired.other)),
                             naming.key_prefix + "other" + suffix});
    result.fields.push_back(
        {vertex_field(naming.metric + "_difference" + suffix,
                      naming.title + (signed_difference ? " difference (BASE - OTHER)"
                                                        : " difference |BASE - OTHER|"),
                      signed_difference ? FieldKind::Signed : FieldKind::Magnitude, naming.unit,
                      std::move(paired.difference)),
         naming.key_prefix + "difference" + suffix});
}

void append_flags(MetricResult& result, const FieldNaming& naming, const CurvatureFlags& base,
                  const CurvatureFlags& other, bool with_no_two_face_edge)
{
    std::vector<double> bits(base.bits.begin(), base.bits.end());
    std::string label = naming.title +
                        " flags of BASE (1 boundary, 2 non-manifold, 4 degenerate, "
                        "8 unreferenced";
    label += with_no_two_face_edge ? ", 16 no two-face edge" : "";
    label += ", 32 next to a zero-area face)";
    ScalarField flags = vertex_field(naming.metric + "_flags", std::move(label), FieldKind::Flags,
                                     "", std::move(bits));
    // Bit i of a value is categories[i] (the figures draw one colour per flag).
    flags.categories = {"boundary",
                        "non-manifold",
                        "degenerate",
                        "unreferenced",
                        with_no_two_face_edge ? "no two-face edge" : "",
                        "next to a zero-area face"};
    result.fields.push_back({std::move(flags), ""});
    add_counts(result, "flagged.", base, with_no_two_face_edge);
    add_counts(result, "flagged_other.", other, with_no_two_face_edge);
    add_warning(result, "BASE", naming, base);
    add_warning(result, "OTHER", naming, other);
}

MetricContributions curvature_contributions(const FieldNaming& naming,
                                            const std::string& short_title,
                                            const std::string& suffix)
{
    MetricContributions c;
    const std::string key = "difference" + suffix;
    c.summary = {{key, naming.title + " difference", naming.unit, Better::Lower}};
    c.quality = {{key + ".mean", short_title + " avg", naming.unit, Better::Lower},
                 {key + ".max", short_title + " max", naming.unit, Better::Lower}};
    c.gui = c.quality;
    c.cached_keys = {neighbourhood_cache_key(), adjacency_cache_key()};
    c.figures = {naming.metric + "_difference" + suffix};
    return c;
}

}  // namespace meshdiff::curvature
