// SPDX-License-Identifier: MIT
// The contract kit's checks of a metric (see plugin_check.h).
#include <algorithm>
#include <cmath>
#include <set>

#include "meshdiff/comparison.h"
#include "meshdiff/engine/compare.h"
#include "meshdiff/errors.h"
#include "meshdiff/metric.h"
#include "meshdiff/stats.h"
#include "plugin_check_detail.h"

namespace meshdiff::engine::check {

namespace {

// The units a column may name: what the summary, the tables and the GUI know how to print.
const std::set<std::string> known_units{"",           "length", "length^2", "length^3", "1/length",
                                        "1/length^2", "%",      "degrees",  "radians",  "s",
                                        "bytes",      "count",  "%diag"};

Verdict unit_problems(const MetricContributions& c)
{
    std::size_t columns = 0;
    for (const auto* list : {&c.summary, &c.quality, &c.gui, &c.plot}) {
        for (const MetricColumn& col : *list) {
            ++columns;
            if (col.path.empty() || col.label.empty()) {
                return bad("a column without path or label");
            }
            if (!known_units.count(col.unit)) {
                return bad("column " + col.path + ": unknown unit '" + col.unit + "'");
            }
        }
    }
    for (const MetricMeasure& m : c.measures) {
        if (m.key.empty() || m.label.empty() || !known_units.count(m.unit)) {
            return bad("measure '" + m.key + "': key, label or unit (" + m.unit + ") missing");
        }
    }
    if (!(c.temporary_bytes_per_face >= 0) || !std::isfinite(c.temporary_bytes_per_face)) {
        return bad("temporary_bytes_per_face must be finite and >= 0");
    }
    return ok(std::to_string(columns) + " columns, " + std::to_string(c.measures.size()) +
              " measures");
}

// The first difference between two results of the same inputs, or "".
std::string result_difference(const MetricResult& a, const MetricResult& b)
{
    if (a.fields.size() != b.fields.size()) {
        return "a different number of fields";
    }
    for (std::size_t f = 0; f < a.fields.size(); ++f) {
        const auto& x = a.fields[f].field.values;
        const auto& y = b.fields[f].field.values;
        if (x.size() != y.size()) {
            return "field " + a.fields[f].field.name + " changed size";
        }
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (!same_value(x[i], y[i])) {
                char buf[160];
                std::snprintf(buf, sizeof buf, "field %s differs at element %zu: %.17g vs %.17g",
                              a.fields[f].field.name.c_str(), i, x[i], y[i]);
                return buf;
            }
        }
    }
    if (a.scalars.size() != b.scalars.size()) {
        return "a different number of scalars";
    }
    for (std::size_t s = 0; s < a.scalars.size(); ++s) {
        if (a.scalars[s].first != b.scalars[s].first ||
            !same_value(a.scalars[s].second, b.scalars[s].second)) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "scalar %s differs: %.17g vs %.17g",
                          a.scalars[s].first.c_str(), a.scalars[s].second, b.scalars[s].second);
            return buf;
        }
    }
    return {};
}

// A value of a mesh (curvature of BASE, of OTHER at the pair) rather than a comparison: not
// zero against itself.
bool per_mesh_key(const std::string& key)
{
    for (const std::string side : {"base", "other"}) {
        if (key == side || key.ends_with("_" + side) || key.ends_with("." + side) ||
            key.starts_with(side + ".") ||
            (key.starts_with(side + "_") && !key.starts_with(side + "_to_"))) {
            return true;
        }
    }
    return false;
}

}  // namespace

void check_metric(Registry& reg, const ComponentInfo& info, const PluginCheckOptions& options,
                  Recorder& rec)
{
    const Metric& metric = reg.metric(info);
    const ParamSet params = Registry::params_for(info, {});
    const TriangleMesh base = kit_sphere(4);
    const TriangleMesh other = kit_bumpy(64, 32, 0.02);
    auto run = [&](const TriangleMesh& b, const TriangleMesh& o, int threads, Progress& progress,
                   double overflow = default_overflow_threshold) {
        Comparison cmp(b, o, options.seed, threads, overflow);
        return Registry::invoke(info, [&] { return metric.compute(cmp, params, progress); });
    };

    MetricContributions declared;
    rec.check("declared contributions valid", [&] {
        declared = Registry::invoke(info, [&] { return metric.contributions(params); });
        return unit_problems(declared);
    });

    MetricResult first;
    bool have_first = false;
    rec.check("fields sized to the vertices or faces of their mesh", [&] {
        first = run(base, other, 0, Progress::none());
        have_first = true;
        for (const MetricField& f : first.fields) {
            const TriangleMesh& m = f.field.side == Side::Base ? base : other;
            const std::size_t n =
                f.field.location == Location::Vertex ? m.n_vertices() : m.n_faces();
            if (f.field.values.size() != n) {
                return bad("field " + f.field.name + " has " +
                           std::to_string(f.field.values.size()) + " values for " +
                           std::to_string(n) + " elements");
            }
            if (f.field.name.empty()) {
                return bad("a field without a name");
            }
        }
        for (const auto& [key, value] : first.scalars) {
            if (key.empty()) {
                return bad("a scalar without a name");
            }
        }
        return ok(std::to_string(first.fields.size()) + " fields, " +
                  std::to_string(first.scalars.size()) + " scalars");
    });

    std::string counts;
    for (int t : kit_thread_counts()) {
        counts += (counts.empty() ? "" : ", ") + std::to_string(t);
    }
    rec.check("same result at " + counts + " threads and with the same seed", [&] {
        if (!have_first) {
            return skip("the first run failed");
        }
        for (int t : kit_thread_counts()) {
            const std::string d = result_difference(first, run(base, other, t, Progress::none()));
            if (!d.empty()) {
                return bad("at " + std::to_string(t) + " threads: " + d);
            }
        }
        const std::string d = result_difference(first, run(base, other, 0, Progress::none()));
        return d.empty() ? ok() : bad("run again: " + d);
    });

    rec.check("a mesh against itself gives 0", [&] {
        const MetricResult self = run(base, base, 0, Progress::none());
        double scale = 1;
        for (const MetricField& f : self.fields) {
            for (double v : f.field.values) {
                if (std::isfinite(v)) {
                    scale = std::max(scale, std::abs(v));
                }
            }
        }
        const double tol = 1e-9 * scale;
        std::size_t checked = 0;
        for (const MetricField& f : self.fields) {
            if (per_mesh_key(f.report_key) || f.report_key.empty()) {
                continue;  // a value of one mesh (curvature), or an unreported flag field
            }
            ++checked;
            for (std::size_t i = 0; i < f.field.values.size(); ++i) {
                const double v = f.field.values[i];
                if (std::isfinite(v) && std::abs(v) > tol) {
                    char buf[160];
                    std::snprintf(buf, sizeof buf, "field %s is %.3g at element %zu",
                                  f.field.name.c_str(), v, i);
                    return bad(buf);
                }
            }
        }
        for (const auto& [key, v] : self.scalars) {
            if (key.ends_with(".change_pct") && std::isfinite(v) && std::abs(v) > 1e-9) {
                return bad("scalar " + key + " is " + std::to_string(v));
            }
        }
        // Lower-is-better columns are errors: zero for identical meshes (the lower end of an
        // interval; its upper end may keep the method's tolerance).
        for (const auto* list : {&declared.summary, &declared.quality}) {
            for (const MetricColumn& col : *list) {
                if (col.better != Better::Lower) {
                    continue;
                }
                for (const auto& [key, v] : self.scalars) {
                    if ((key == col.path || key == col.path + ".lower") && std::isfinite(v) &&
                        std::abs(v) > tol) {
                        return bad("column " + col.path + " is " + std::to_string(v));
                    }
                }
            }
        }
        return ok(std::to_string(checked) + " comparison fields");
    });

    rec.check("a difference of undefined or overflowed values is undefined or overflowed", [&] {
        if (!have_first) {
            return skip("the first run failed");
        }
        // Every (base<S>, other<S>, difference<S>) triple of per-vertex fields, S a suffix.
        std::vector<std::string> suffixes;
        auto has = [](const MetricResult& r, const std::string& key) -> const std::vector<double>* {
            for (const MetricField& f : r.fields) {
                if (f.report_key == key && f.field.location == Location::Vertex) {
                    return &f.field.values;
                }
            }
            return nullptr;
        };
        for (const MetricField& f : first.fields) {
            if (f.report_key.starts_with("difference")) {
                const std::string sfx = f.report_key.substr(10);
                if (has(first, "base" + sfx) && has(first, "other" + sfx)) {
                    suffixes.push_back(sfx);
                }
            }
        }
        if (suffixes.empty()) {
            return skip("no base, other and difference fields (DESIGN §3's rule is about them)");
        }
        std::size_t operands = 0;
        for (const std::string& sfx : suffixes) {
            // A MAX below half of the values: the rule must hold for the run's threshold,
            // whatever it is, not only for the paper's 3.4e10.
            std::vector<double> mags;
            for (double v : *has(first, "base" + sfx)) {
                if (std::isfinite(v)) {
                    mags.push_back(std::abs(v));
                }
            }
            if (mags.empty()) {
                continue;
            }
            std::nth_element(mags.begin(), mags.begin() + mags.size() / 2, mags.end());
            const double threshold = std::max(mags[mags.size() / 2], 1e-300);
            const MetricResult r = run(base, other, 0, Progress::none(), threshold);
            const auto* bv = has(r, "base" + sfx);
            const auto* ov = has(r, "other" + sfx);
            const auto* dv = has(r, "difference" + sfx);
            if (!bv || !ov || !dv) {
                return bad("the fields changed with the overflow threshold");
            }
            auto special = [&](double v) { return !std::isfinite(v) || std::abs(v) > threshold; };
            for (std::size_t i = 0; i < dv->size(); ++i) {
                if (special((*bv)[i]) || special((*ov)[i])) {
                    ++operands;
                    if (!special((*dv)[i])) {
                        char buf[220];
                        std::snprintf(buf, sizeof buf,
                                      "difference%s at vertex %zu: base %.3g, other %.3g with MAX "
                                      "%.3g, but the difference %.3g is an ordinary value",
                                      sfx.c_str(), i, (*bv)[i], (*ov)[i], threshold, (*dv)[i]);
                        return bad(buf);
                    }
                }
            }
        }
        return ok(std::to_string(operands) + " vertices with a special operand");
    });

    rec.check("every declared column, measure, figure and summary entry is reported", [&] {
        CompareSettings s;
        s.metrics = {info.id};
        s.seed = options.seed;
        s.full_summaries = false;
        const CompareOutput out = compare_meshes(reg, base, other, s);
        const MetricReport* m = out.report.metric(info.id);
        if (!m) {
            return bad("the engine's report has no entry for it");
        }
        for (const auto* list :
             {&declared.summary, &declared.quality, &declared.gui, &declared.plot}) {
            for (const MetricColumn& col : *list) {
                if (!m->reports(col.path)) {
                    return bad("column '" + col.path + "' is not in the report");
                }
            }
        }
        for (const MetricMeasure& meas : declared.measures) {
            for (const char* part : {".base", ".other", ".change_pct"}) {
                if (!m->reports(meas.key + part)) {
                    return bad("measure scalar '" + meas.key + part + "' is not reported");
                }
            }
        }
        for (const std::string& fig : declared.figures) {
            const bool found = std::any_of(out.vertex_fields.begin(), out.vertex_fields.end(),
                                           [&](const ScalarField& f) { return f.name == fig; });
            if (!found) {
                return bad("figure field '" + fig + "' is not produced");
            }
        }
        if (!declared.mesh_summary.empty()) {
            const MetricResult self = run(base, base, 0, Progress::none());
            for (const SummaryEntry& e : declared.mesh_summary) {
                const bool found =
                    std::any_of(self.scalars.begin(), self.scalars.end(), [&](const auto& sc) {
                        return sc.first == "base." + e.key || sc.first == e.key + ".base";
                    });
                if (!found) {
                    return bad("summary entry '" + e.key + "' is not reported for BASE");
                }
            }
        }
        return ok();
    });

    if (options.large) {
        const TriangleMesh big_base = kit_sphere(6);
        const TriangleMesh big_other = kit_bumpy(256, 128, 0.02);
        check_progress_and_cancel(rec, [&](Progress& p) { (void)run(big_base, big_other, 0, p); });
    }
}

}  // namespace meshdiff::engine::check
