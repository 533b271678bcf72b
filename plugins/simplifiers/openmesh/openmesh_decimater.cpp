// SPDX-License-Identifier: MIT
#include "openmesh_decimater.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModEdgeLengthT.hh>
#include <OpenMesh/Tools/Decimater/ModHausdorffT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/Observer.hh>

#include "meshdiff/errors.h"

namespace meshdiff::openmesh_decimater {

namespace {

struct Traits : OpenMesh::DefaultTraits
{
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    VertexAttributes(OpenMesh::Attributes::Status);
    EdgeAttributes(OpenMesh::Attributes::Status);
    FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;
using CollapseInfo = OpenMesh::Decimater::CollapseInfoT<Mesh>;

// ModQuadric with the quadric weight W tracked beside each quadric, so that its error can be
// turned into a distance (see the header) for the reported error and for a MaxError target.
class ModQuadricTracked : public OpenMesh::Decimater::ModQuadricT<Mesh>
{
public:
    using Base = OpenMesh::Decimater::ModQuadricT<Mesh>;
    using Handle = OpenMesh::Decimater::ModHandleT<ModQuadricTracked>;

    explicit ModQuadricTracked(Mesh& mesh) : Base(mesh) { mesh.add_property(weight_); }
    ~ModQuadricTracked() override { Base::mesh().remove_property(weight_); }

    //! Squared RMS plane distance a collapse may reach (normalised units); infinity = no limit.
    void set_max_rms_squared(double e2) { max_rms_squared_ = e2; }
    double max_rms() const { return std::sqrt(max_rms_squared_seen_); }
    double max_quadric_error() const { return max_quadric_error_; }

    void initialize() override
    {
        Base::initialize();
        Mesh& m = Base::mesh();
        for (auto v : m.vertices()) m.property(weight_, v) = 0;
        // The same area weights ModQuadricT::initialize() multiplies each plane quadric by.
        for (auto f : m.faces()) {
            auto fv = m.fv_iter(f);
            const auto v0 = *fv;
            const auto v1 = *++fv;
            const auto v2 = *++fv;
            const double area =
                0.5 * ((m.point(v1) - m.point(v0)) % (m.point(v2) - m.point(v0))).norm();
            for (auto v : {v0, v1, v2}) m.property(weight_, v) += area;
        }
        max_rms_squared_seen_ = 0;
        max_quadric_error_ = 0;
    }

    float collapse_priority(const CollapseInfo& ci) override
    {
        const float q = Base::collapse_priority(ci);
        if (q == static_cast<float>(Base::ILLEGAL_COLLAPSE))
            return q;
        if (std::isfinite(max_rms_squared_) && q > max_rms_squared_ * weight(ci))
            return static_cast<float>(Base::ILLEGAL_COLLAPSE);
        return q;
    }

    void preprocess_collapse(const CollapseInfo& ci) override
    {
        Base::preprocess_collapse(ci);
        const double q = Base::collapse_priority(ci);
        const double w = weight(ci);
        max_quadric_error_ = std::max(max_quadric_error_, q);
        if (w > 0)
            max_rms_squared_seen_ = std::max(max_rms_squared_seen_, q / w);
    }

    void postprocess_collapse(const CollapseInfo& ci) override
    {
        Base::postprocess_collapse(ci);
        Base::mesh().property(weight_, ci.v1) += Base::mesh().property(weight_, ci.v0);
    }

private:
    double weight(const CollapseInfo& ci)
    {
        return Base::mesh().property(weight_, ci.v0) + Base::mesh().property(weight_, ci.v1);
    }

    OpenMesh::VPropHandleT<double> weight_;
    double max_rms_squared_ = std::numeric_limits<double>::infinity();
    double max_rms_squared_seen_ = 0;
    double max_quadric_error_ = 0;
};

// Forwards cancellation to the Decimater, which polls abort() every `interval` collapses.
class CancelObserver final : public OpenMesh::Decimater::Observer
{
public:
    CancelObserver(Progress& progress, std::size_t planned)
        : Observer(1024), progress_(progress), planned_(std::max<std::size_t>(planned, 1))
    {
    }
    void notify(std::size_t step) override
    {
        progress_.report(0.1 + 0.85 * std::min(1.0, double(step) / double(planned_)), "decimate");
    }
    bool abort() const override { return progress_.cancelled(); }

private:
    Progress& progress_;
    std::size_t planned_;
};

// Mutes OpenMesh's error stream ("complex edge") for its lifetime; plugins never print.
class MutedOmerr
{
public:
    MutedOmerr() : was_enabled_(::omerr().is_enabled()) { ::omerr().disable(); }
    ~MutedOmerr()
    {
        if (was_enabled_)
            ::omerr().enable();
    }
    MutedOmerr(const MutedOmerr&) = delete;
    MutedOmerr& operator=(const MutedOmerr&) = delete;

private:
    bool was_enabled_;
};

std::string format_number(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace

SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                        const Settings& settings, Progress& progress)
{
    progress.check(0, "openmesh");
    const Aabb box = bounding_box(input);
    const double diag = box.diagonal() > 0 ? box.diagonal() : 1.0;
    const Vec3 centre = (box.min + box.max) * 0.5;

    Mesh mesh;
    mesh.reserve(input.n_vertices(), input.n_faces() * 3 / 2, input.n_faces());
    std::vector<Mesh::VertexHandle> handles;
    handles.reserve(input.n_vertices());
    for (const Vec3& p : input.positions) {
        const Vec3 q = (p - centre) / diag;
        handles.push_back(mesh.add_vertex(Mesh::Point(q.x, q.y, q.z)));
    }
    std::size_t skipped = 0;
    {
        const MutedOmerr muted;
        for (const Face& f : input.faces) {
            if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
                ++skipped;
                continue;
            }
            if (!mesh.add_face(handles[f[0]], handles[f[1]], handles[f[2]]).is_valid())
                ++skipped;
        }
    }
    if (mesh.n_faces() == 0)
        throw InvalidInputError("OpenMesh accepted none of the " + std::to_string(input.n_faces()) +
                                " faces (non-manifold or degenerate input)");
    mesh.update_face_normals();
    progress.check(0.1, "openmesh");

    using Decimater = OpenMesh::Decimater::DecimaterT<Mesh>;
    Decimater decimater(mesh);
    ModQuadricTracked::Handle quadric;
    decimater.add(quadric);
    OpenMesh::Decimater::ModNormalFlippingT<Mesh>::Handle normal_flipping;
    decimater.add(normal_flipping);
    decimater.module(normal_flipping).set_max_normal_deviation(settings.max_normal_deviation_deg);
    OpenMesh::Decimater::ModHausdorffT<Mesh>::Handle hausdorff;
    if (settings.hausdorff) {
        decimater.add(hausdorff);
        decimater.module(hausdorff).set_tolerance(settings.hausdorff_tolerance / diag);
    }
    OpenMesh::Decimater::ModAspectRatioT<Mesh>::Handle aspect;
    if (settings.aspect_ratio) {
        decimater.add(aspect);
        decimater.module(aspect).set_aspect_ratio(static_cast<float>(settings.min_aspect_ratio));
    }
    OpenMesh::Decimater::ModEdgeLengthT<Mesh>::Handle edge_length;
    if (settings.edge_length) {
        decimater.add(edge_length);
        decimater.module(edge_length).set_edge_length(settings.max_edge_length / diag);
    }
    const bool max_error = target.kind == SimplifyTarget::Kind::MaxError;
    if (max_error) {
        const double e = target.value / diag;
        decimater.module(quadric).set_max_rms_squared(e * e);
    }
    if (!decimater.initialize())
        throw InvalidInputError("OpenMesh's Decimater did not initialise");  // no priority module

    const std::size_t target_faces = target.faces_for(input.n_faces());
    const std::size_t before = mesh.n_faces();
    CancelObserver observer(progress,
                            max_error ? before / 2 : (before - std::min(before, target_faces)) / 2);
    decimater.set_observer(&observer);
    const std::size_t collapses =
        max_error ? decimater.decimate(0) : decimater.decimate_to_faces(0, target_faces);
    decimater.set_observer(nullptr);
    progress.check(0.95, "openmesh");

    SimplifyResult result;
    std::vector<std::uint32_t> remap(input.n_vertices(), std::numeric_limits<std::uint32_t>::max());
    for (auto fh : mesh.faces()) {
        if (mesh.status(fh).deleted())
            continue;
        Face out;
        int k = 0;
        for (auto v : mesh.fv_range(fh)) {
            const auto idx = static_cast<std::uint32_t>(v.idx());
            if (remap[idx] == std::numeric_limits<std::uint32_t>::max()) {
                remap[idx] = static_cast<std::uint32_t>(result.mesh.positions.size());
                result.mesh.positions.push_back(input.positions[idx]);
                result.vertex_origin.push_back(idx);
            }
            out[k++] = remap[idx];
        }
        result.mesh.faces.push_back(out);
    }
    const ModQuadricTracked& q = decimater.module(quadric);
    result.reported_error = q.max_rms() * diag;
    result.scalars = {{"collapses", static_cast<double>(collapses)},
                      {"skipped_faces", static_cast<double>(skipped)},
                      {"max_quadric_error", q.max_quadric_error() * std::pow(diag, 4)}};
    if (skipped > 0) {
        result.warnings.push_back(std::to_string(skipped) + " of " +
                                  std::to_string(input.n_faces()) +
                                  " input faces skipped: OpenMesh refuses complex edges, complex "
                                  "vertices and repeated corners");
    }
    const std::size_t faces = result.mesh.n_faces();
    if (max_error && result.reported_error > target.value) {
        result.warnings.push_back("max error " + format_number(target.value) +
                                  " exceeded: " + format_number(result.reported_error) +
                                  " (OpenMesh does not re-rate collapses whose target vertex "
                                  "changed since they were queued)");
    }
    if (!max_error && faces > target_faces) {
        result.warnings.push_back("target " + std::to_string(target_faces) +
                                  " faces not reached: " + std::to_string(faces) +
                                  " faces, no legal collapse left");
    }
    progress.check(1, "openmesh");
    return result;
}

}  // namespace meshdiff::openmesh_decimater
