// SPDX-License-Identifier: MIT
// One rasterisation of a mesh, coloured many times.
#pragma once

#include <cstdint>
#include <vector>

#include "meshdiff/mesh.h"
#include "meshdiff/render/camera.h"
#include "meshdiff/render/image.h"
#include "meshdiff/render/renderer.h"

namespace meshdiff::render {

//! \brief A visibility buffer: where each triangle of a mesh lands in a picture, kept so that the
//! mesh can be coloured again and again without drawing it again.
//!
//! Every pixel keeps 2×2 samples (supersampling, in place of the 4× MSAA of render_to_image):
//! per sample the visible triangle, two of its barycentric coordinates (perspective-correct) and
//! the light. shade() then makes the picture for any per-vertex colours as the renderer's
//! fragment shader does, colour · light with the colour interpolated over the triangle, averaged
//! over the samples: a pass over the pixels instead of a draw. It pays where one mesh is shown in
//! many colourings (compare --images draws BASE up to nine times): on llvmpipe a 70k-triangle
//! mesh takes ~30 ms to draw and a few to shade.
//!
//! Only opaque colours and the flat and smooth styles (see can_shade); draw anything else.
//! \pre a GL 3.3 context is current during construction; `mesh` outlives the buffer (shade reads
//! its faces) and is the mesh `gpu` was made from.
class VisibilityBuffer
{
public:
    //! Draws `gpu` (its offset included) once, at twice width and height without multisampling.
    //! \throw InvalidInputError for a size outside what the GL renderbuffers allow (at 2×);
    //!        GraphicsError when the shaders or the framebuffer fail.
    VisibilityBuffer(const MeshRenderer& renderer, const TriangleMesh& mesh, const GpuMesh& gpu,
                     const Camera& camera, const DrawStyle& style, int width, int height);

    //! Whether a width × height buffer is worth its memory: its samples take 64 bytes per pixel
    //! (as much again in the GL target while it is read), 4× a multisampled picture's, so up to
    //! 256 MB of samples (about 2000 × 2000 pixels); larger pictures are drawn as they are.
    static bool affordable(int width, int height);

    //! Whether shade() gives what MeshRenderer would draw: flat or smooth shading and every
    //! colour opaque (alpha ≥ 0.999, the fragment shader's own test).
    static bool can_shade(const DrawStyle& style, const std::vector<Rgba>& colors);

    //! The width × height picture with these per-vertex colours (empty: the neutral grey).
    //! \throw InvalidInputError when colors is neither empty nor one per vertex.
    Image shade(const std::vector<Rgba>& colors) const;

    int width() const { return width_; }
    int height() const { return height_; }

private:
    struct Sample
    {
        std::uint32_t face;  //!< the face index + 1; 0 is the background
        float b1, b2;        //!< barycentric weights of the face's second and third corners
        float light;         //!< ambient + (1 − ambient)·|n·l|, or 1 without lighting
        // The fragment shader writes the floats' bits to an RGBA32UI target, read back as is.
    };
    const TriangleMesh* mesh_;
    int width_, height_;
    Rgba background_;
    std::vector<Sample> samples_;  //!< (2·width) × (2·height), row 0 at the top
};

}  // namespace meshdiff::render
