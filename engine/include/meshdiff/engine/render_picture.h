// SPDX-License-Identifier: MIT
// `meshdiff render MESH [--field NAME [--from FIELDS.ply]] [--mapping ID] [--view az,el]
// [--size WxH] [--shading S] -o OUT.png`: one offscreen picture of a mesh or of a field on it.
#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "meshdiff/registry.h"
#include "meshdiff/render/image.h"
#include "meshdiff/render/renderer.h"

namespace meshdiff::engine {

struct RenderSettings
{
    std::string mesh;     //!< path or gen: URI
    std::string field;    //!< per-vertex field to show; empty: the mesh's own colours or grey
    std::string from;     //!< file holding the field (a `compare --fields` PLY); empty: `mesh`
    std::string mapping;  //!< id or short name; empty: rainbow, or coolwarm for signed fields
    ParamOverrides overrides;
    double azimuth = 30, elevation = 20;  //!< degrees (render::fit_camera)
    int width = 1024, height = 768;       //!< the whole picture, colour bar included
    render::Shading shading = render::Shading::Smooth;
    std::string output;  //!< .png, written atomically
};

//! \brief Renders the picture of `settings` (without writing it).
//! A field is signed (FieldKind::Signed, centred maps) when it has finite values of both signs.
//! \throw IOError, InvalidInputError ("FIELDS.ply: no vertex field 'x' (has: a, b)", vertex
//!        counts that differ), ParamError, Error (unknown mapping), GraphicsError.
render::Image render_picture(Registry& registry, const RenderSettings& settings);

//! The per-vertex field `name` of `mesh`.
//! \throw InvalidInputError "SOURCE: no vertex field 'x' (has: a, b)".
const NamedField& find_vertex_field(const TriangleMesh& mesh, std::string_view name,
                                    std::string_view source);

//! \brief The picture of a mesh in memory (settings.mesh, field and from are not read), coloured
//! by `field` when it is not null (one value per vertex; its name labels the colour bar).
//! \throw InvalidInputError (a field of another length), ParamError, Error, GraphicsError.
render::Image render_mesh_picture(Registry& registry, const TriangleMesh& mesh,
                                  const NamedField* field, const RenderSettings& settings);

//! render_picture, then the PNG to settings.output. \throw as render_picture, IOError.
void run_render(Registry& registry, const RenderSettings& settings);

//! "30,20" -> {30, 20}. \throw ParamError "--view expects AZIMUTH,ELEVATION in degrees".
std::pair<double, double> parse_view(std::string_view text);
//! "800x600" -> {800, 600}, each in [16, 8192]. \throw ParamError.
std::pair<int, int> parse_size(std::string_view text);

}  // namespace meshdiff::engine
