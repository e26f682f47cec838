#include "render/Impostors.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "render/RendererState.h"

namespace scree::gpu {

namespace {
gl::Texture atlasTexture(GLenum format, int size) {
    gl::Texture t = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(t.id(), 1, format, size, size);
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}
}  // namespace

Status bakeImpostor(ShaderLibrary& shaders, const Mesh& mesh, GLint baseVertex, size_t firstIndex, GLsizei count, float radius,
                    Impostor& out) {
    Result<unsigned> p = shaders.program("impostor_bake.vert", "impostor_bake.frag", {});
    if (!p) return p.takeError();
    const int size = kImpostorGrid * kImpostorFrame;
    out.pos = atlasTexture(GL_RGBA16F, size);
    out.frame = atlasTexture(GL_RGBA16F, size);
    out.uv = atlasTexture(GL_RG16F, size);
    out.radius = radius;
    gl::Renderbuffer depth = gl::createRenderbuffer();
    glNamedRenderbufferStorage(depth.id(), GL_DEPTH_COMPONENT24, size, size);
    gl::Framebuffer fbo = gl::createFramebuffer();
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, out.pos.id(), 0);
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT1, out.frame.id(), 0);
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT2, out.uv.id(), 0);
    glNamedFramebufferRenderbuffer(fbo.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
    const GLenum buffers[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glNamedFramebufferDrawBuffers(fbo.id(), 3, buffers);
    if (glCheckNamedFramebufferStatus(fbo.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return makeError("impostor: the atlas framebuffer is incomplete");
    const float zero[4] = {0.f, 0.f, 0.f, 0.f}, one = 1.f;
    for (int k = 0; k < 3; ++k) glClearNamedFramebufferfv(fbo.id(), GL_COLOR, k, zero);
    glClearNamedFramebufferfv(fbo.id(), GL_DEPTH, 0, &one);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glUseProgram(*p);
    glUniform1i(glGetUniformLocation(*p, "uImpostorGrid"), kImpostorGrid);
    glUniform1f(glGetUniformLocation(*p, "uImpostorRadius"), radius);
    const GLint frameLoc = glGetUniformLocation(*p, "uFrame");
    glBindVertexArray(mesh.vao.id());
    for (int j = 0; j < kImpostorGrid; ++j)
        for (int i = 0; i < kImpostorGrid; ++i) {
            glViewport(i * kImpostorFrame, j * kImpostorFrame, kImpostorFrame, kImpostorFrame);
            glUniform2i(frameLoc, i, j);
            glDrawElementsBaseVertex(GL_TRIANGLES, count, GL_UNSIGNED_INT, reinterpret_cast<const void*>(firstIndex * sizeof(uint32_t)),
                                     baseVertex);
        }
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // Each frame's covered rectangle, from the atlas read back once (a one-off 16 MB at bake).
    std::vector<float> rgba(size_t(size) * size_t(size) * 4);
    glGetTextureImage(out.pos.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * sizeof(float)), rgba.data());
    std::vector<float> alpha(size_t(size) * size_t(size));
    for (size_t k = 0; k < alpha.size(); ++k) alpha[k] = rgba[4 * k + 3];
    const std::vector<glm::vec4> rects = impostorFrameBounds(alpha, kImpostorGrid, kImpostorFrame);
    out.bounds = atlasTexture(GL_RGBA32F, kImpostorGrid);
    glTextureSubImage2D(out.bounds.id(), 0, 0, 0, kImpostorGrid, kImpostorGrid, GL_RGBA, GL_FLOAT, rects.data());
    out.baked = true;
    return okStatus();
}

std::vector<glm::vec4> impostorFrameBounds(const std::vector<float>& alpha, int grid, int frame) {
    const int size = grid * frame;
    std::vector<glm::vec4> out(size_t(grid) * size_t(grid), glm::vec4(1.f, 1.f, -1.f, -1.f));
    for (int j = 0; j < grid; ++j)
        for (int i = 0; i < grid; ++i) {
            int x0 = frame, y0 = frame, x1 = -1, y1 = -1;
            for (int y = 0; y < frame; ++y)
                for (int x = 0; x < frame; ++x)
                    if (alpha[size_t(j * frame + y) * size_t(size) + size_t(i * frame + x)] != 0.f) {
                        x0 = std::min(x0, x), x1 = std::max(x1, x);
                        y0 = std::min(y0, y), y1 = std::max(y1, y);
                    }
            if (x1 < 0) continue;
            // Texel t covers 2t/frame - 1 .. 2(t+1)/frame - 1; one texel more each side (the
            // bisection and the normals read a texel's neighbours).
            auto at = [&](int t) { return std::clamp(2.f * float(t) / float(frame) - 1.f, -1.f, 1.f); };
            out[size_t(j * grid + i)] = glm::vec4(at(x0 - 1), at(y0 - 1), at(x1 + 2), at(y1 + 2));
        }
    return out;
}

void bindImpostor(const Impostor& imp, GLuint program, const glm::vec4& raySource, float pixelsPerRadian) {
    glBindTextureUnit(16, imp.bounds.id());
    glBindTextureUnit(13, imp.pos.id());
    glBindTextureUnit(14, imp.frame.id());
    glBindTextureUnit(15, imp.uv.id());
    glUniform1i(glGetUniformLocation(program, "uImpostorGrid"), kImpostorGrid);
    glUniform1f(glGetUniformLocation(program, "uImpostorRadius"), imp.radius);
    glUniform4fv(glGetUniformLocation(program, "uRaySource"), 1, glm::value_ptr(raySource));
    glUniform1f(glGetUniformLocation(program, "uPixelsPerMetre"), pixelsPerRadian);
}

}  // namespace scree::gpu

namespace scree {

// The renderer's impostor programs and its lazy bake (RendererState.h).
Result<GLuint> Renderer::State::impostorDepthProgram() {
    Result<unsigned> p = shaders.program("impostor.vert", "depth_only.frag", {"DEPTH_ONLY", "IMPOSTOR"});
    if (!p) return p.takeError();
    return GLuint(*p);
}

Result<GLuint> Renderer::State::impostorPickProgram() {
    Result<unsigned> p = shaders.program("impostor.vert", "pick.frag", {"PICK", "IMPOSTOR"});
    if (!p) return p.takeError();
    return GLuint(*p);
}

Status Renderer::State::ensureImpostors(const gpu::RockGroups& groups) {
    for (size_t a = 0; a < groups.assets() && a < assets.size(); ++a) {
        Asset& A = assets[a];
        if (A.impostor.baked || groups.count(a, gpu::kImpostorSlot) == 0 || A.lodIndexCount.empty()) continue;
        // The second-finest LOD: within 0.3 % of the finest's shape (the default boulder), a
        // quarter of its triangles; the frames' texels are far coarser.
        const size_t l = A.lodIndexCount.size() > 1 ? 1 : 0;
        if (Status s = gpu::bakeImpostor(shaders, A.mesh, A.lodBaseVertex[l], A.lodFirstIndex[l], A.lodIndexCount[l], A.rock->radius,
                                         A.impostor);
            !s)
            return s;
    }
    return okStatus();
}

}  // namespace scree
