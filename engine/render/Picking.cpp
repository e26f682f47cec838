// Picking: an id pass (every instance's row + 1 into an R32UI target, the terrain's row for the
// terrain) with a depth texture, over the scissored pixels asked about; the nearest wins.
#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <set>

#include "render/RendererState.h"

namespace scree {

namespace {
// The view of a pick: the same camera, LODs and culling as the main pass.
struct PickView {
    gpu::Frame frame{};
    glm::mat4 viewProj;
};

Status drawIds(Renderer::State& S, const Camera& cam, int width, int height, int x0, int y0, int x1, int y1, PickView& out) {
    if (width < 1 || height < 1) return makeError("pick: the view is empty");
    if (S.pickW != width || S.pickH != height || !S.pickFbo) {
        S.pickW = width;
        S.pickH = height;
        S.pickFbo = gl::createFramebuffer();
        S.pickIds = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(S.pickIds.id(), 1, GL_R32UI, width, height);
        S.pickDepth = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(S.pickDepth.id(), 1, GL_DEPTH_COMPONENT32F, width, height);
        glNamedFramebufferTexture(S.pickFbo.id(), GL_COLOR_ATTACHMENT0, S.pickIds.id(), 0);
        glNamedFramebufferTexture(S.pickFbo.id(), GL_DEPTH_ATTACHMENT, S.pickDepth.id(), 0);
    }
    gpu::Frame& f = out.frame;
    f.view = glm::lookAt(cam.position, cam.target, glm::vec3(0, 1, 0));
    if (std::fabs(glm::normalize(cam.target - cam.position).y) > 0.999f) f.view = glm::lookAt(cam.position, cam.target, glm::vec3(0, 0, -1));
    f.proj = glm::perspective(glm::radians(cam.fov), float(width) / float(height), cam.nearPlane, cam.farPlane);
    f.viewProj = f.proj * f.view;
    f.cameraPos = glm::vec4(cam.position, 1.f);
    f.options = glm::ivec4(0, 0, int(S.instances.capacity()), 0);
    out.viewProj = f.viewProj;
    glNamedBufferSubData(S.frameUbo.id(), 0, sizeof f, &f);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, S.frameUbo.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, S.instances.buffer());
    S.terrain.bind();

    const float pixelsPerRadian = 0.5f * float(height) / std::tan(glm::radians(cam.fov) * 0.5f);
    // Rocks and terrain as the main pass draws them at the default RenderOptions (to the pixel).
    const RenderOptions defaults;
    auto rockLod = [&](const glm::vec4& s, size_t asset) {
        return gpu::rockLodOnScreen(S.rockLods, s, asset, cam.position, pixelsPerRadian, defaults);
    };
    // The terrain as the main pass draws it at the default RenderOptions (its surface, to the pixel).
    auto chunkLod = [&](const gpu::TerrainChunk& c) {
        return gpu::terrainLodOnScreen(c, cam.position, pixelsPerRadian, float(kTerrainChunkQuads) * S.terrain.spacing(), defaults.lodScale);
    };
    const gpu::Frustum frustum(f.viewProj);
    std::vector<uint32_t> visible;
    gpu::RockGroups lodCounts;
    gpu::selectInstances(S.instances.spheres(), S.instances.assets(), S.rockLods, frustum, true, rockLod, visible, lodCounts, &S.hiddenRows);
    std::vector<glm::ivec4> chunks;
    size_t chunkCounts[kTerrainLodCount] = {};
    if (S.terrain.has()) gpu::selectChunks(S.terrain.chunks(), S.terrain.side(), frustum, true, chunkLod, chunks, chunkCounts);
    S.visible.upload(visible.data(), visible.size() * sizeof(uint32_t));
    S.chunks.upload(chunks.data(), chunks.size() * sizeof(glm::ivec4));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, S.visible.buffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, S.chunks.buffer.id());

    Result<GLuint> rockProg = S.pickProgram(false), terrainProg = S.pickProgram(true), impostorProg = S.impostorPickProgram();
    if (!rockProg) return rockProg.takeError();
    if (!impostorProg) return impostorProg.takeError();
    if (Status st = S.ensureImpostors(lodCounts); !st) return st;
    S.raySource = glm::vec4(cam.position, 1.f);
    S.pixelsPerRadian = pixelsPerRadian;
    S.impostorFade = glm::vec2(gpu::impostorSwitchPerMetre(pixelsPerRadian, defaults), std::max(defaults.impostorFade, 0.f));
    if (!terrainProg) return terrainProg.takeError();
    glBindFramebuffer(GL_FRAMEBUFFER, S.pickFbo.id());
    glViewport(0, 0, width, height);
    // Only the pixels asked about (GL's rows go up: flip y).
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, height - y1, x1 - x0, y1 - y0);
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferuiv(S.pickFbo.id(), GL_COLOR, 0, zero);
    float one = 1.f;
    glClearNamedFramebufferfv(S.pickFbo.id(), GL_DEPTH, 0, &one);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    if (S.terrain.has()) S.terrain.draw(*terrainProg, S.instances.terrainRow(), chunkCounts, 0);
    if (!visible.empty()) S.drawRocks(*rockProg, *impostorProg, lodCounts, 0, nullptr);
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);
    return okStatus();
}
}  // namespace

Result<PickHit> Renderer::pick(const World& w, const Camera& cam, int width, int height, int x, int y) {
    if (Status s = sync(w); !s) return s.takeError();
    if (x < 0 || y < 0 || x >= width || y >= height) return PickHit{};
    State& S = *mState;
    PickView view;
    if (Status s = drawIds(S, cam, width, height, x, y, x + 1, y + 1, view); !s) return s.takeError();
    GLuint id = 0;
    float depth = 1.f;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, S.pickFbo.id());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(x, height - 1 - y, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &id);
    glReadPixels(x, height - 1 - y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    PickHit hit;
    if (id == 0 || size_t(id - 1) >= w.table().size()) return hit;
    hit.hit = true;
    hit.row = long(id - 1);
    hit.address = w.addressOf(size_t(hit.row));
    // The surface's world position: the pixel's centre at its depth, through the inverse view.
    const glm::vec4 ndc((float(x) + 0.5f) / float(width) * 2.f - 1.f, 1.f - (float(y) + 0.5f) / float(height) * 2.f, depth * 2.f - 1.f, 1.f);
    const glm::vec4 p = glm::inverse(view.viewProj) * ndc;
    hit.position = glm::vec3(p) / p.w;
    return hit;
}

Result<std::vector<Address>> Renderer::pickRect(const World& w, const Camera& cam, int width, int height, int x0, int y0, int x1, int y1) {
    if (Status s = sync(w); !s) return s.takeError();
    x0 = std::clamp(std::min(x0, x1), 0, width);
    x1 = std::clamp(std::max(x0, x1), 0, width);
    y0 = std::clamp(std::min(y0, y1), 0, height);
    y1 = std::clamp(std::max(y0, y1), 0, height);
    std::vector<Address> out;
    if (x1 <= x0 || y1 <= y0) return out;
    State& S = *mState;
    PickView view;
    if (Status s = drawIds(S, cam, width, height, x0, y0, x1, y1, view); !s) return s.takeError();
    std::vector<GLuint> ids(size_t(x1 - x0) * size_t(y1 - y0));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, S.pickFbo.id());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(x0, height - y1, x1 - x0, y1 - y0, GL_RED_INTEGER, GL_UNSIGNED_INT, ids.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::set<GLuint> rows(ids.begin(), ids.end());
    const long terrain = w.scene().hasTerrain ? long(w.table().terrainRow()) : -1;
    for (GLuint id : rows) {
        if (id == 0 || long(id - 1) == terrain || size_t(id - 1) >= w.table().size()) continue;
        out.push_back(w.addressOf(size_t(id - 1)));
    }
    return out;
}

}  // namespace scree
