// Depth passes: the sun's shadow map and the shelter maps (one per deposit direction). Both are
// orthographic along their direction, fitted by fitDirectional(), and cached by the renderer
// until their direction, their placement or their casters change.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/RendererState.h"

namespace scree::gpu {

DirectionalFit fitDirectional(const glm::vec3& dir, float distance, int size, const Camera& cam, const glm::mat4& view, float aspect,
                              const TerrainPatches& terrain) {
    float dist = distance > 0.f ? distance : std::min(cam.farPlane, 400.f);
    glm::mat4 invView = glm::inverse(view);
    float ty = std::tan(glm::radians(cam.fov) * 0.5f), tx = ty * aspect;
    glm::vec3 pts[8];
    int k = 0;
    for (float d : {cam.nearPlane, dist})
        for (int sx : {-1, 1})
            for (int sy : {-1, 1}) pts[k++] = glm::vec3(invView * glm::vec4(float(sx) * tx * d, float(sy) * ty * d, -d, 1.f));
    glm::vec3 centre(0.f);
    for (const glm::vec3& p : pts) centre += p / 8.f;
    float radius = 0.f;
    for (const glm::vec3& p : pts) radius = std::max(radius, glm::length(p - centre));
    // Orbit-proof: around the camera's target when it lies within the covered distance, with the
    // radius that covers the whole view from there (an orbit keeps both).
    const float toTarget = glm::length(cam.target - cam.position);
    if (toTarget > cam.nearPlane && toTarget < dist) {
        centre = cam.target;
        radius = 0.f;
        for (const glm::vec3& p : pts) radius = std::max(radius, glm::length(p - centre));
    }
    if (terrain.has()) {  // no need to cover more than the terrain
        const glm::vec2 range = terrain.heightRange();
        float tr = 0.5f * terrain.size() * 1.4143f + 0.5f * (range.y - range.x);
        if (tr < radius) {
            radius = tr;
            centre = glm::vec3(0.f, 0.5f * (range.x + range.y), 0.f);
        }
    }
    // The radius from the corners moves in its last bits as the camera turns about the target
    // (float rounding): rounded up to 1/64 of its power of two, so that an orbit keeps the map
    // bit for bit (on the 512 m large level every orbit frame re-rendered both maps before).
    {
        const float q = std::exp2(std::floor(std::log2(std::max(radius, 1e-6f)))) / 64.f;
        radius = std::ceil(radius / q) * q;
    }
    glm::vec3 up = std::fabs(dir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    glm::mat4 lightView = glm::lookAt(glm::vec3(0.f), -dir, up);
    glm::vec3 lc = glm::vec3(lightView * glm::vec4(centre, 1.f));
    float texel = 2.f * radius / float(size);
    lc.x = std::floor(lc.x / texel) * texel;
    lc.y = std::floor(lc.y / texel) * texel;
    // Casters between the sphere and the source (a hill outside the view) still cast.
    const glm::vec2 range = terrain.heightRange();
    float extra = terrain.has() ? (range.y - range.x) / std::max(std::fabs(dir.y), 0.1f) : radius;
    glm::mat4 proj = glm::ortho(lc.x - radius, lc.x + radius, lc.y - radius, lc.y + radius, -lc.z - radius - extra, -lc.z + radius);
    return {proj * lightView, texel};
}

int renderDepthPass(Renderer::State& S, const glm::mat4& viewProj, float texel, GLuint fbo, int size, bool terrainCasts) {
    const Frustum frustum(viewProj);
    // LODs by the map's texel, not the screen, so the map does not depend on the camera: rocks
    // within half a texel of error (the lookups' normal offset covers it), terrain posts at the
    // stride closest to the texel.
    // Impostors where their texels are within half a map texel too (their depth is as close).
    auto lodInMap = [&S, texel](const glm::vec4& sph, size_t asset) {
        if (2.f * sph.w / float(kImpostorFrame) <= 0.5f * texel) return kImpostorSlot;
        return S.rockLods.within(asset, sph.w, 0.5f * texel);
    };
    std::vector<uint32_t> rocks;
    RockGroups rockCounts;
    if (S.gpuCullThisFrame) {  // the same rule in cull.comp (lodInMap), all rows (hidden ones cast too)
        Result<RockGroups> g = S.cull.run(S.shaders, {.viewProj = viewProj, .screen = false, .texel = texel}, S.cullAssets(), S.cull.casters);
        if (!g) return 0;
        rockCounts = std::move(*g);
    } else {
        selectInstances(S.instances.spheres(), S.instances.assets(), S.rockLods, frustum, true, lodInMap, rocks, rockCounts);
    }
    std::vector<glm::ivec4> chunks;
    size_t chunkCounts[kTerrainLodCount] = {};
    if (S.terrain.has() && terrainCasts) {
        const int lod = terrainLodForTexel(S.terrain.spacing(), texel);
        selectChunks(S.terrain.chunks(), S.terrain.side(), frustum, true, [lod](const TerrainChunk&) { return lod; }, chunks, chunkCounts);
    }
    if (!S.gpuCullThisFrame) S.casters.upload(rocks.data(), rocks.size() * sizeof(uint32_t));
    S.casterChunks.upload(chunks.data(), chunks.size() * sizeof(glm::ivec4));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, S.gpuCullThisFrame ? S.cull.casters.visible.id() : S.casters.buffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, S.casterChunks.buffer.id());

    Result<GLuint> dRock = S.depthProgram(false), dTerrain = S.depthProgram(true), dImpostor = S.impostorDepthProgram();
    if (!dRock || !dTerrain || !dImpostor) return 0;
    if (!S.ensureImpostors(rockCounts)) return 0;
    // The rays travel the way the map looks (depth grows along it).
    S.raySource = glm::vec4(glm::normalize(glm::vec3(glm::inverse(viewProj) * glm::vec4(0.f, 0.f, 1.f, 0.f))), 0.f);
    S.pixelsPerRadian = 0.f;
    S.impostorFade = glm::vec2(0.f);  // no cross-fade in a depth map
    glDisable(GL_CULL_FACE);  // rocks are closed; both faces keep thin parts casting
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.f);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, size, size);
    float one = 1.f;
    glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &one);
    for (GLuint p : {*dRock, *dTerrain, *dImpostor}) {
        glUseProgram(p);
        glUniformMatrix4fv(glGetUniformLocation(p, "uDepthViewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
    }
    glUseProgram(*dImpostor);
    glUniform1f(glGetUniformLocation(*dImpostor, "uDepthBias"), 1.5f * texel);
    int draws = 0;
    if (S.terrain.has() && terrainCasts) draws += S.terrain.draw(*dTerrain, S.instances.terrainRow(), chunkCounts, 0);
    if (S.gpuCullThisFrame) {
        GLuint programs[kRockSlots];
        for (GLuint& q : programs) q = *dRock;
        programs[kImpostorSlot] = *dImpostor;
        draws += S.drawRocksIndirect(programs, rockCounts, S.cull.casters, nullptr);
    } else {
        draws += S.drawRocks(*dRock, *dImpostor, rockCounts, 0, nullptr);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    return draws;
}

}  // namespace scree::gpu
