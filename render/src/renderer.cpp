// SPDX-License-Identifier: MIT
#include "meshdiff/render/renderer.h"

#include <algorithm>
#include <string>
#include <utility>

#include "gl_program.h"

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/render/headless_context.h"

namespace meshdiff::render {

Shading parse_shading(std::string_view name)
{
    if (name == "flat") {
        return Shading::Flat;
    }
    if (name == "smooth") {
        return Shading::Smooth;
    }
    if (name == "wireframe") {
        return Shading::Wireframe;
    }
    if (name == "wireframe-shaded") {
        return Shading::WireframeShaded;
    }
    throw ParamError("shading '" + std::string(name) +
                     "': expected flat, smooth, wireframe or wireframe-shaded");
}

namespace {

std::vector<float> pack_colors(const std::vector<Rgba>& colors, std::size_t n)
{
    std::vector<float> out(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const Rgba& c = colors.empty() ? neutral_grey : colors[i];
        out[4 * i] = c.r;
        out[4 * i + 1] = c.g;
        out[4 * i + 2] = c.b;
        out[4 * i + 3] = c.a;
    }
    return out;
}

void check_colors(const std::vector<Rgba>& colors, std::size_t n)
{
    if (!colors.empty() && colors.size() != n) {
        throw InvalidInputError("renderer: " + std::to_string(colors.size()) + " colours for " +
                                std::to_string(n) + " vertices");
    }
}

// The vertex shader moves to eye space. With GEOMETRY, a geometry shader follows: it sees whole
// triangles, so it gives the face normal (flat shading) and each corner's window-space distance
// to the opposite edge (single-pass wireframe, Bærentzen et al. 2006) without unindexing the
// mesh. Without, the fragment shader finds the face normal from derivatives: flat and smooth
// shading need no geometry shader, which llvmpipe runs per triangle on the drawing thread (a
// picture then takes about half the time there).
constexpr const char* vertex_body = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform vec3 u_offset;
#if GEOMETRY
out VertexData { vec3 eye_pos; vec3 normal; vec4 color; } v_out;
#define EYE_POS v_out.eye_pos
#define NORMAL v_out.normal
#define COLOR v_out.color
#else
out vec3 f_eye_pos;
out vec3 f_normal;
out vec4 f_color;
#define EYE_POS f_eye_pos
#define NORMAL f_normal
#define COLOR f_color
#endif
void main()
{
    vec4 p = u_view * vec4(a_position + u_offset, 1.0);
    EYE_POS = p.xyz;
    NORMAL = mat3(u_view) * a_normal;
    COLOR = a_color;
    gl_Position = u_projection * p;
}
)";

constexpr const char* geometry_src = R"(#version 330 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in VertexData { vec3 eye_pos; vec3 normal; vec4 color; } g_in[];
uniform vec2 u_viewport;
out vec3 f_normal;
flat out vec3 f_face_normal;
out vec4 f_color;
noperspective out vec3 f_edge;
void main()
{
    vec2 s[3];
    for (int i = 0; i < 3; ++i) {
        s[i] = 0.5 * u_viewport * gl_in[i].gl_Position.xy / gl_in[i].gl_Position.w;
    }
    float area2 = abs((s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[2].x - s[0].x) * (s[1].y - s[0].y));
    vec3 h = vec3(area2 / max(length(s[2] - s[1]), 1e-6),
                  area2 / max(length(s[2] - s[0]), 1e-6),
                  area2 / max(length(s[1] - s[0]), 1e-6));
    vec3 fn = cross(g_in[1].eye_pos - g_in[0].eye_pos, g_in[2].eye_pos - g_in[0].eye_pos);
    fn = length(fn) > 0.0 ? normalize(fn) : vec3(0.0, 0.0, 1.0);
    for (int i = 0; i < 3; ++i) {
        f_normal = g_in[i].normal;
        f_face_normal = fn;
        f_color = g_in[i].color;
        f_edge = vec3(0.0);
        f_edge[i] = h[i];
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
)";

// The light of a fragment, shared by the picture's and the visibility buffer's fragment shaders
// so that the two agree: the face normal, or with smooth shading the interpolated vertex normal;
// a headlight along the view axis, two-sided (the back of an open sheet is lit like its front).
constexpr const char* light_src = R"(
uniform int u_shading;  // 0 flat, 1 smooth, 2 wireframe, 3 wireframe over smooth
uniform bool u_lighting;
uniform float u_ambient;
float light(vec3 face_normal, vec3 vertex_normal)
{
    vec3 n = face_normal;
    if (u_shading != 0 && length(vertex_normal) > 1e-12) {
        n = normalize(vertex_normal);
    }
    return u_lighting ? u_ambient + (1.0 - u_ambient) * abs(n.z) : 1.0;
}
)";

constexpr const char* fragment_body = R"(
in vec3 f_normal;
in vec4 f_color;
#if WIRE
flat in vec3 f_face_normal;
noperspective in vec3 f_edge;
#else
in vec3 f_eye_pos;
#endif
uniform int u_pass;  // 0 opaque fragments, 1 transparent fragments
uniform vec4 u_wire_color;
uniform float u_wire_width;
out vec4 o_color;
void main()
{
#if WIRE
    vec3 n = f_face_normal;
#else
    // The face normal from the screen derivatives of the eye position: a quad's derivatives
    // come from one triangle's plane, so this is that triangle's normal.
    vec3 n = cross(dFdx(f_eye_pos), dFdy(f_eye_pos));
    n = length(n) > 0.0 ? normalize(n) : vec3(0.0, 0.0, 1.0);
#endif
    vec4 c = vec4(f_color.rgb * light(n, f_normal), f_color.a);
#if WIRE
    float d = min(f_edge.x, min(f_edge.y, f_edge.z));
    float wire = 1.0 - smoothstep(u_wire_width - 0.5, u_wire_width + 0.5, d);
    if (u_shading == 2) {
        c.a *= wire;
        if (c.a <= 0.004) {
            discard;
        }
    } else if (u_shading == 3) {
        c.rgb = mix(c.rgb, u_wire_color.rgb, wire * u_wire_color.a);
    }
#endif
    bool opaque = c.a >= 0.999;
    if ((u_pass == 0) != opaque) {
        discard;
    }
    o_color = c;
}
)";

GLint uniform(unsigned program, const char* name)
{
    return glGetUniformLocation(program, name);
}

// The visibility buffer's program: the vertex stage above, and a geometry stage that hands
// each corner its barycentric unit vector (interpolated perspective-correctly, as the colours
// are) and the face index through gl_PrimitiveID.

constexpr const char* id_geometry_src = R"(#version 330 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in VertexData { vec3 eye_pos; vec3 normal; vec4 color; } g_in[];
out vec3 f_normal;
flat out vec3 f_face_normal;
out vec2 f_bary;
void main()
{
    vec3 fn = cross(g_in[1].eye_pos - g_in[0].eye_pos, g_in[2].eye_pos - g_in[0].eye_pos);
    fn = length(fn) > 0.0 ? normalize(fn) : vec3(0.0, 0.0, 1.0);
    for (int i = 0; i < 3; ++i) {
        f_normal = g_in[i].normal;
        f_face_normal = fn;
        f_bary = vec2(i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0);
        gl_PrimitiveID = gl_PrimitiveIDIn;
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
)";

constexpr const char* id_fragment_body = R"(
in vec3 f_normal;
flat in vec3 f_face_normal;
in vec2 f_bary;
out uvec4 o_sample;
void main()
{
    o_sample = uvec4(uint(gl_PrimitiveID) + 1u, floatBitsToUint(f_bary.x),
                     floatBitsToUint(f_bary.y), floatBitsToUint(light(f_face_normal, f_normal)));
}
)";

}  // namespace

bool any_translucent(const std::vector<Rgba>& colors)
{
    return std::any_of(colors.begin(), colors.end(), [](const Rgba& c) { return c.a < 0.999f; });
}

GpuMesh::GpuMesh(const TriangleMesh& mesh, const std::vector<Rgba>& colors)
    : vertex_count_(mesh.n_vertices()),
      index_count_(3 * mesh.n_faces()),
      box_(bounding_box(mesh)),
      translucent_(any_translucent(colors))
{
    if (mesh.empty()) {
        throw InvalidInputError("renderer: the mesh has no faces to draw");
    }
    check_colors(colors, vertex_count_);
    std::vector<float> pos(3 * vertex_count_), nrm(3 * vertex_count_);
    const std::vector<Vec3> normals = vertex_normals(mesh);
    for (std::size_t i = 0; i < vertex_count_; ++i) {
        for (int k = 0; k < 3; ++k) {
            pos[3 * i + k] = static_cast<float>(mesh.positions[i][k]);
            nrm[3 * i + k] = static_cast<float>(normals[i][k]);
        }
    }
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    auto attribute = [](GLuint& buffer, GLuint location, int size, const std::vector<float>& data,
                        GLenum usage) {
        glGenBuffers(1, &buffer);
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)),
                     data.data(), usage);
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, 0, nullptr);
    };
    attribute(positions_, 0, 3, pos, GL_STATIC_DRAW);
    attribute(normals_, 1, 3, nrm, GL_STATIC_DRAW);
    attribute(colors_, 2, 4, pack_colors(colors, vertex_count_), GL_DYNAMIC_DRAW);
    glGenBuffers(1, &indices_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
    static_assert(sizeof(Face) == 3 * sizeof(std::uint32_t));
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index_count_ * 4),
                 mesh.faces.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
}

GpuMesh::GpuMesh(GpuMesh&& o) noexcept
    : vao_(std::exchange(o.vao_, 0)),
      positions_(std::exchange(o.positions_, 0)),
      normals_(std::exchange(o.normals_, 0)),
      colors_(std::exchange(o.colors_, 0)),
      indices_(std::exchange(o.indices_, 0)),
      vertex_count_(o.vertex_count_),
      index_count_(o.index_count_),
      box_(o.box_),
      offset_(o.offset_),
      translucent_(o.translucent_)
{
}

GpuMesh::~GpuMesh()
{
    if (vao_) {
        const GLuint buffers[] = {positions_, normals_, colors_, indices_};
        glDeleteBuffers(4, buffers);
        glDeleteVertexArrays(1, &vao_);
    }
}

void GpuMesh::set_colors(const std::vector<Rgba>& colors)
{
    check_colors(colors, vertex_count_);
    translucent_ = any_translucent(colors);
    const std::vector<float> data = pack_colors(colors, vertex_count_);
    glBindBuffer(GL_ARRAY_BUFFER, colors_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(data.size() * sizeof(float)),
                    data.data());
}

Aabb GpuMesh::bounds() const
{
    return {box_.min + offset_, box_.max + offset_};
}

MeshRenderer::MeshRenderer()
{
    const auto version = [](const char* define) {
        return std::string("#version 330 core\n#define ") + define + "\n";
    };
    const std::string geometry_vs = version("GEOMETRY 1") + vertex_body;
    const std::string plain_vs = version("GEOMETRY 0") + vertex_body;
    const std::string wire_fs = version("WIRE 1") + light_src + fragment_body;
    const std::string plain_fs = version("WIRE 0") + light_src + fragment_body;
    const std::string id_fs = std::string("#version 330 core\n") + light_src + id_fragment_body;
    program_ = detail::link_program({{GL_VERTEX_SHADER, geometry_vs.c_str()},
                                     {GL_GEOMETRY_SHADER, geometry_src},
                                     {GL_FRAGMENT_SHADER, wire_fs.c_str()}});
    try {
        plain_program_ = detail::link_program(
            {{GL_VERTEX_SHADER, plain_vs.c_str()}, {GL_FRAGMENT_SHADER, plain_fs.c_str()}});
        visibility_program_ = detail::link_program({{GL_VERTEX_SHADER, geometry_vs.c_str()},
                                                    {GL_GEOMETRY_SHADER, id_geometry_src},
                                                    {GL_FRAGMENT_SHADER, id_fs.c_str()}});
    } catch (...) {
        glDeleteProgram(program_);
        glDeleteProgram(plain_program_);
        throw;
    }
}

MeshRenderer::~MeshRenderer()
{
    glDeleteProgram(program_);
    glDeleteProgram(plain_program_);
    glDeleteProgram(visibility_program_);
}

namespace {

// What every draw sets first: the viewport, a cleared depth buffer and depth test, the program
// and the uniforms every program reads (unknown names are -1, which GL ignores).
void start_draw(unsigned program, const Camera& camera, const DrawStyle& style, int width,
                int height)
{
    glViewport(0, 0, width, height);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glUseProgram(program);
    glUniformMatrix4fv(uniform(program, "u_view"), 1, GL_FALSE, camera.view.data());
    glUniformMatrix4fv(uniform(program, "u_projection"), 1, GL_FALSE, camera.projection.data());
    glUniform2f(uniform(program, "u_viewport"), float(width), float(height));
    glUniform1i(uniform(program, "u_shading"), static_cast<int>(style.shading));
    glUniform1i(uniform(program, "u_lighting"), style.lighting ? 1 : 0);
    glUniform1f(uniform(program, "u_ambient"), style.ambient);
}

void draw_mesh(GLint offset, const GpuMesh& m)
{
    glUniform3f(offset, float(m.offset().x), float(m.offset().y), float(m.offset().z));
    glBindVertexArray(m.vao());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.index_count()), GL_UNSIGNED_INT, nullptr);
}

}  // namespace

void MeshRenderer::draw(const std::vector<const GpuMesh*>& meshes, const Camera& camera,
                        const DrawStyle& style, int width, int height) const
{
    const bool wire =
        style.shading == Shading::Wireframe || style.shading == Shading::WireframeShaded;
    const unsigned program = wire ? program_ : plain_program_;
    glClearColor(style.background.r, style.background.g, style.background.b, style.background.a);
    glClear(GL_COLOR_BUFFER_BIT);
    start_draw(program, camera, style, width, height);
    glUniform4f(uniform(program, "u_wire_color"), style.wire_color.r, style.wire_color.g,
                style.wire_color.b, style.wire_color.a);
    glUniform1f(uniform(program, "u_wire_width"), style.wire_width);
    const GLint pass = uniform(program, "u_pass");
    const GLint offset = uniform(program, "u_offset");
    for (int p = 0; p < 2; ++p) {
        glUniform1i(pass, p);
        if (p == 1) {
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        }
        for (const GpuMesh* m : meshes) {
            // The transparent pass draws only meshes with a translucent colour, or the wireframe
            // that fades its edges: any other would be rasterised and shaded again to discard
            // every fragment (on llvmpipe, half the time of a picture).
            if (p == 1 && !m->translucent() && style.shading != Shading::Wireframe) {
                continue;
            }
            draw_mesh(offset, *m);
        }
    }
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

void MeshRenderer::draw_visibility(const GpuMesh& mesh, const Camera& camera,
                                   const DrawStyle& style, int width, int height) const
{
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, zero);
    start_draw(visibility_program_, camera, style, width, height);
    draw_mesh(uniform(visibility_program_, "u_offset"), mesh);
    glBindVertexArray(0);
}

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : width_(width), height_(height)
{
    GLint max_size = 0, max_samples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (width < 1 || height < 1 || width > max_size || height > max_size) {
        throw InvalidInputError("picture size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside 1.." +
                                std::to_string(max_size));
    }
    samples = std::clamp(samples, 0, int(max_samples));
    glGenRenderbuffers(1, &msaa_color_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glGenRenderbuffers(1, &msaa_depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
    const GLenum msaa_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (msaa_status != GL_FRAMEBUFFER_COMPLETE || status != GL_FRAMEBUFFER_COMPLETE) {
        release();
        throw GraphicsError("renderer: framebuffer incomplete (status " +
                            std::to_string(msaa_status) + ", " + std::to_string(status) + ")");
    }
}

OffscreenTarget::~OffscreenTarget()
{
    release();
}

void OffscreenTarget::release()
{
    const GLuint fbos[] = {msaa_fbo_, fbo_};
    glDeleteFramebuffers(2, fbos);
    const GLuint rbs[] = {msaa_color_, msaa_depth_, color_};
    glDeleteRenderbuffers(3, rbs);
    msaa_fbo_ = fbo_ = msaa_color_ = msaa_depth_ = color_ = 0;
}

void OffscreenTarget::bind() const
{
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glViewport(0, 0, width_, height_);
}

Image OffscreenTarget::read() const
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    return read_framebuffer(fbo_, width_, height_);
}

Image read_framebuffer(unsigned fbo, int width, int height)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    Image img(width, height);
    std::vector<Rgba8> rows(img.pixels().size());
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // GL rows go bottom-up; images top-down.
    const auto w = static_cast<std::size_t>(width);
    for (int y = 0; y < height; ++y) {
        std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * w), w,
                    img.pixels().begin() + static_cast<std::ptrdiff_t>(y * w));
    }
    return img;
}

Image render_to_image(const MeshRenderer& renderer, const OffscreenTarget& target,
                      const std::vector<const GpuMesh*>& meshes, const Camera& camera,
                      const DrawStyle& style)
{
    target.bind();
    renderer.draw(meshes, camera, style, target.width(), target.height());
    return target.read();
}

Image render_to_image(const MeshRenderer& renderer, const std::vector<const GpuMesh*>& meshes,
                      const Camera& camera, const DrawStyle& style, int width, int height)
{
    const OffscreenTarget target(width, height);
    return render_to_image(renderer, target, meshes, camera, style);
}

}  // namespace meshdiff::render
