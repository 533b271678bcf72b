// SPDX-License-Identifier: MIT
// The OpenGL 3.3 core drawing code. It takes an already-current context (HeadlessContext, or the
// GUI's GLFW window) and a target framebuffer size; it never creates a context itself.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "meshdiff/mesh.h"
#include "meshdiff/render/camera.h"
#include "meshdiff/render/image.h"

namespace meshdiff::render {

//! `--shading`: flat (one normal per face), smooth (vertex normals), wireframe (edges only, in
//! the vertex colours) and wireframe-shaded (dark edges over smooth shading).
enum class Shading { Flat, Smooth, Wireframe, WireframeShaded };

//! \throw ParamError "shading 'x': expected flat, smooth, wireframe or wireframe-shaded".
Shading parse_shading(std::string_view name);

//! \brief How a scene is drawn.
struct DrawStyle
{
    Shading shading = Shading::Smooth;
    //! Headlight (a directional light along the view axis) plus ambient, two-sided:
    //! colour · (ambient + (1 − ambient)·|n·l|). ambient = 0.4 keeps the colormap hue readable on
    //! faces turned away from the light. Off: the vertex colours unchanged.
    bool lighting = true;
    float ambient = 0.4f;
    Rgba background{1, 1, 1, 1};
    Rgba wire_color{0.1f, 0.1f, 0.1f, 1};
    float wire_width = 1.0f;  //!< pixels
};

//! The colour of a mesh drawn without colours.
inline constexpr Rgba neutral_grey{0.75f, 0.75f, 0.75f, 1};

//! Whether any colour has alpha < 0.999: the fragment shader's test for a transparent fragment.
bool any_translucent(const std::vector<Rgba>& colors);

//! \brief One mesh in GPU memory: positions and normals uploaded once, colours in their own
//! buffer so that a new mapping recolours without touching the geometry.
//! \pre a GL 3.3 context is current whenever a member is called, and while it is destroyed.
class GpuMesh
{
public:
    //! \param colors empty (neutral grey) or one per vertex.
    //! \throw InvalidInputError when colors has the wrong size or the mesh has no faces.
    explicit GpuMesh(const TriangleMesh& mesh, const std::vector<Rgba>& colors = {});
    ~GpuMesh();
    GpuMesh(GpuMesh&& other) noexcept;
    GpuMesh& operator=(GpuMesh&&) = delete;
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    //! Replaces the per-vertex colours (alpha < 1 is drawn transparent).
    //! \throw InvalidInputError when the count is not one per vertex.
    void set_colors(const std::vector<Rgba>& colors);
    //! A translation applied when drawing (the overlay's registration).
    void set_offset(const Vec3& offset) { offset_ = offset; }
    const Vec3& offset() const { return offset_; }
    //! Bounding box of the positions after the offset.
    Aabb bounds() const;

    unsigned vao() const { return vao_; }
    std::size_t index_count() const { return index_count_; }
    //! Whether any vertex colour has alpha < 0.999 (the renderer's transparent pass needs it).
    bool translucent() const { return translucent_; }

private:
    unsigned vao_ = 0, positions_ = 0, normals_ = 0, colors_ = 0, indices_ = 0;
    std::size_t vertex_count_ = 0, index_count_ = 0;
    Aabb box_;
    Vec3 offset_;
    bool translucent_ = false;
};

//! \brief The shader program and the two-pass draw.
//!
//! Opaque fragments (alpha ≥ 0.999) are drawn first with depth writes; then the transparent ones
//! over them, blended, without depth writes (sort-free: overlapping transparent layers blend in
//! draw order). \pre a GL 3.3 core context is current.
class MeshRenderer
{
public:
    //! \throw GraphicsError when a shader does not compile or link (with the GL log).
    MeshRenderer();
    ~MeshRenderer();
    MeshRenderer(const MeshRenderer&) = delete;
    MeshRenderer& operator=(const MeshRenderer&) = delete;

    //! Clears and draws `meshes` into the bound framebuffer of size width × height.
    void draw(const std::vector<const GpuMesh*>& meshes, const Camera& camera,
              const DrawStyle& style, int width, int height) const;
    //! Clears the bound RGBA32UI framebuffer to 0 and draws `mesh` into it as VisibilityBuffer
    //! reads it: per sample the face index + 1, two barycentric weights and the light (float
    //! bits), with the light of draw()'s fragment shader.
    void draw_visibility(const GpuMesh& mesh, const Camera& camera, const DrawStyle& style,
                         int width, int height) const;

private:
    unsigned program_ = 0;        //!< with the geometry shader: the wireframe styles
    unsigned plain_program_ = 0;  //!< without: flat and smooth
    unsigned visibility_program_ = 0;
};

//! \brief A multisampled framebuffer object with a resolve target and readback.
//! \pre a GL 3.3 core context is current.
class OffscreenTarget
{
public:
    //! \param samples MSAA samples, reduced to what the implementation offers.
    //! \throw GraphicsError when the framebuffer is incomplete; InvalidInputError for a size
    //!        outside [1, GL_MAX_RENDERBUFFER_SIZE].
    OffscreenTarget(int width, int height, int samples = 4);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    //! Binds the multisampled framebuffer for drawing and sets the viewport.
    void bind() const;
    //! Resolves the samples and reads the pixels back (row 0 at the top).
    Image read() const;
    int width() const { return width_; }
    int height() const { return height_; }

private:
    void release();

    int width_, height_;
    unsigned msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0, fbo_ = 0, color_ = 0;
};

//! \brief The width × height RGBA pixels of framebuffer `fbo` (single-sampled), row 0 at the top
//! (GL's rows go bottom-up). Leaves the default framebuffer bound. \pre a current GL context.
Image read_framebuffer(unsigned fbo, int width, int height);

//! Renders `meshes` into `target` and reads it back: one target serves every picture of its size
//! (a new one per picture costs its multisampled buffers' allocation and zeroing each time).
Image render_to_image(const MeshRenderer& renderer, const OffscreenTarget& target,
                      const std::vector<const GpuMesh*>& meshes, const Camera& camera,
                      const DrawStyle& style);

//! Renders `meshes` into a new width × height image: OffscreenTarget + MeshRenderer::draw.
Image render_to_image(const MeshRenderer& renderer, const std::vector<const GpuMesh*>& meshes,
                      const Camera& camera, const DrawStyle& style, int width, int height);

}  // namespace meshdiff::render
