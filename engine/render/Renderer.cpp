// The orchestrating renderer: syncs the world to the GPU (InstanceBuffer, TerrainPatches, the
// materials), keeps the depth maps (DepthPasses.cpp) and draws the main pass into the target.
//
// [SECTION] index: State helpers · Creation and sync · The frame · Output
#include "render/Renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/Output.h"
#include "render/RendererState.h"

namespace scree {

// [SECTION] State helpers
void DynamicBuffer::upload(const void* data, size_t bytes) {
    if (!buffer || bytes > capacity) {
        capacity = std::max<size_t>(bytes, 256) * 3 / 2;
        buffer = gl::createBuffer();
        glNamedBufferData(buffer.id(), GLsizeiptr(capacity), nullptr, GL_DYNAMIC_DRAW);
    }
    if (bytes) glNamedBufferSubData(buffer.id(), 0, GLsizeiptr(bytes), data);
}

namespace {
constexpr GLenum kPipelineTargets[4] = {GL_VERTEX_SHADER_INVOCATIONS_ARB, GL_PRIMITIVES_SUBMITTED_ARB, GL_CLIPPING_OUTPUT_PRIMITIVES_ARB,
                                        GL_FRAGMENT_SHADER_INVOCATIONS_ARB};
}

void PipelineQuery::begin() {
    for (int k = 0; k < 4; ++k) {
        if (!q[k]) {
            GLuint id = 0;
            glGenQueries(1, &id);  // glCreateQueries refuses these targets in a 4.5 context (Mesa)
            q[k] = gl::Query(id);
        }
        glBeginQuery(kPipelineTargets[k], q[k].id());
    }
    active = true;
}

void PipelineQuery::end() {
    for (int k = 0; k < 4; ++k) glEndQuery(kPipelineTargets[k]);
}

void PipelineQuery::read(PipelineCounts& out) {
    if (!active) return;
    GLuint64 v[4] = {0, 0, 0, 0};
    for (int k = 0; k < 4; ++k) glGetQueryObjectui64v(q[k].id(), GL_QUERY_RESULT, &v[k]);
    out = {v[0], v[1], v[2], v[3]};
    active = false;
}

Result<GLuint> Renderer::State::program(const ShaderVariant& v) {
    const char* vs = v.terrain ? "terrain.vert" : v.impostor ? "impostor.vert" : "mesh.vert";
    Result<unsigned> p = shaders.program(vs, v.model == ShadingModel::BasicPhong ? "basic_phong.frag" : "deposit.frag", v.defines());
    if (!p) return p.takeError();
    return GLuint(*p);
}

Result<GLuint> Renderer::State::depthProgram(bool terrainPass) {
    Result<unsigned> p = shaders.program(terrainPass ? "terrain.vert" : "mesh.vert", "depth_only.frag", {"DEPTH_ONLY"});
    if (!p) return p.takeError();
    return GLuint(*p);
}

Result<GLuint> Renderer::State::pickProgram(bool terrainPass) {
    Result<unsigned> p = shaders.program(terrainPass ? "terrain.vert" : "mesh.vert", "pick.frag", {"PICK"});
    if (!p) return p.takeError();
    return GLuint(*p);
}

void Renderer::State::ensureShadowMap(int size) {
    if (size == shadowSize) return;
    shadowSize = size;
    shadowMap = gpu::makeDepthTexture(GL_TEXTURE_2D, size, 1);
    shadowFbo = gl::createFramebuffer();
    glNamedFramebufferTexture(shadowFbo.id(), GL_DEPTH_ATTACHMENT, shadowMap.id(), 0);
    glNamedFramebufferDrawBuffer(shadowFbo.id(), GL_NONE);
    shadowCache.valid = false;
}

void Renderer::State::ensureShelterMaps(int size) {
    if (size == shelterSize) return;
    shelterSize = size;
    shelterMaps = gpu::makeDepthTexture(GL_TEXTURE_2D_ARRAY, size, kMaxShelterMaps);
    for (int l = 0; l < kMaxShelterMaps; ++l) {
        shelterFbo[l] = gl::createFramebuffer();
        glNamedFramebufferTextureLayer(shelterFbo[l].id(), GL_DEPTH_ATTACHMENT, shelterMaps.id(), 0, l);
        glNamedFramebufferDrawBuffer(shelterFbo[l].id(), GL_NONE);
        shelterCache[l].valid = false;
    }
}

void Renderer::State::uploadPresetMaps(const std::vector<PresetImages>& maps) {
    std::vector<const Image*> ds, nm, pk;
    for (const PresetImages& m : maps) {
        ds.push_back(&m.diffuseSpecular);
        nm.push_back(&m.normal);
        pk.push_back(&m.packed);
    }
    depositArrays[0] = gpu::uploadImages(GL_TEXTURE_2D_ARRAY, ds, true);
    depositArrays[1] = gpu::uploadImages(GL_TEXTURE_2D_ARRAY, nm, false);
    depositArrays[2] = gpu::uploadImages(GL_TEXTURE_2D_ARRAY, pk, false);
}

int Renderer::State::drawRocks(GLuint p, GLuint impostorProgram, const gpu::RockGroups& groups, size_t base, size_t* triangles) const {
    GLuint programs[gpu::kRockSlots];
    for (GLuint& q : programs) q = p;
    programs[gpu::kImpostorSlot] = impostorProgram;
    return drawRocks(programs, groups, base, triangles);
}

int Renderer::State::drawRocks(const GLuint programs[gpu::kRockSlots], const gpu::RockGroups& groups, size_t base, size_t* triangles,
                               const bool* merged) const {
    size_t first = base;
    int draws = 0;
    GLuint current = 0;
    GLint baseLoc = -1;
    for (size_t a = 0; a < groups.assets() && a < assets.size(); ++a) {
        const Asset& A = assets[a];
        if (groups.assetTotal(a) == 0) continue;
        if (merged) gpu::bindMaterial(A.maps, *merged, depositArrays);
        glBindVertexArray(A.mesh.vao.id());
        for (size_t l = 0; l < A.lodIndexCount.size() && l < size_t(kMaxRockLods); ++l) {
            const size_t n = groups.count(a, int(l));
            if (n == 0) continue;
            if (programs[l] != current) {
                current = programs[l];
                glUseProgram(current);
                baseLoc = glGetUniformLocation(current, "uVisibleBase");
            }
            glUniform1i(baseLoc, GLint(first));
            glUniform1f(glGetUniformLocation(current, "uImpostorRadius"), A.rock ? A.rock->radius : 1.f);
            glUniform2f(glGetUniformLocation(current, "uImpostorFade"), impostorFade.x, impostorFade.y);
            glDrawElementsInstancedBaseVertex(GL_TRIANGLES, A.lodIndexCount[l], GL_UNSIGNED_INT,
                                              reinterpret_cast<const void*>(A.lodFirstIndex[l] * sizeof(uint32_t)), GLsizei(n),
                                              A.lodBaseVertex[l]);
            if (triangles) *triangles += size_t(A.lodIndexCount[l] / 3) * n;
            first += n;
            ++draws;
        }
        if (const size_t n = groups.count(a, gpu::kImpostorSlot); n > 0 && A.impostor.baked && programs[gpu::kImpostorSlot]) {
            const GLuint ip = programs[gpu::kImpostorSlot];
            glUseProgram(ip);
            current = ip;
            baseLoc = glGetUniformLocation(ip, "uVisibleBase");
            gpu::bindImpostor(A.impostor, ip, raySource, pixelsPerRadian);
            glUniform2f(glGetUniformLocation(ip, "uImpostorFade"), impostorFade.x, impostorFade.y);
            glUniform1i(baseLoc, GLint(first));
            glBindVertexArray(emptyVao.id());
            glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(n));
            if (triangles) *triangles += 2 * n;
            first += n;
            ++draws;
        } else {
            first += n;  // keeps the ranges of the assets after it
        }
    }
    return draws;
}

// [SECTION] Creation and sync
Renderer::Renderer() = default;
Renderer::~Renderer() = default;

size_t Renderer::instanceCount() const { return mState->instances.rockCount(); }

Result<std::unique_ptr<Renderer>> Renderer::create(const std::string& shaderDir) {
    std::unique_ptr<Renderer> r(new Renderer());
    r->mState = std::make_unique<State>(shaderDir.empty() ? defaultShaderDirectory() : shaderDir);
    r->mState->frameUbo = gl::createBuffer();
    glNamedBufferData(r->mState->frameUbo.id(), sizeof(gpu::Frame), nullptr, GL_DYNAMIC_DRAW);
    r->mState->emptyVao = gl::createVertexArray();
    if (Status s = r->compileShaders(); !s) return s.takeError();
    return r;
}

// The programs of a default frame (merged deposit shading, drop shadow, UV mapping, shelter, sun
// shadows) are built up front, so a broken shader fails here with its file and line; other
// variants are built on first use (each costs llvmpipe ~0.15 s to compile).
Status Renderer::compileShaders() {
    for (bool terrain : {false, true}) {
        if (Status s = compileVariant({.terrain = terrain, .shelter = true, .sunShadows = true}); !s) return s;
        if (Result<GLuint> p = mState->depthProgram(terrain); !p) return p.takeError();
    }
    if (Status s = compileVariant({.shelter = true, .sunShadows = true, .pixelParams = true}); !s) return s;
    return okStatus();
}

Status Renderer::compileVariant(const ShaderVariant& v) {
    if (Result<GLuint> p = mState->program(v); !p) return p.takeError();
    return okStatus();
}

Status Renderer::sync(const World& w) {
    State& S = *mState;
    mSync = {};
    const bool fresh = S.world != &w;
    WorldChanges changes;
    if (fresh) changes.everything = true;
    else changes = w.changesSince(S.revision);
    const bool all = fresh || changes.everything;
    // The world's assets live in its cache: another address is another asset.
    // Each asset: all its LODs in one buffer pair, and its maps.
    if (all || S.assets.size() != w.assetCount()) {
        S.assets.clear();
        S.assets.resize(w.assetCount());
        ++S.castersGeneration;
    }
    S.rockLods.count.resize(w.assetCount());
    S.rockLods.relativeError.resize(w.assetCount());
    for (size_t a = 0; a < w.assetCount(); ++a) {
        Renderer::State::Asset& A = S.assets[a];
        if (A.rock != &w.rock(a)) {
            TriMesh merged;
            A.lodBaseVertex.clear();
            A.lodFirstIndex.clear();
            A.lodIndexCount.clear();
            for (const TriMesh& m : w.rock(a).lods) {
                A.lodBaseVertex.push_back(GLint(merged.vertices.size()));
                A.lodFirstIndex.push_back(merged.indices.size());
                A.lodIndexCount.push_back(GLsizei(m.indices.size()));
                merged.vertices.insert(merged.vertices.end(), m.vertices.begin(), m.vertices.end());
                merged.indices.insert(merged.indices.end(), m.indices.begin(), m.indices.end());
            }
            A.mesh = gpu::uploadMesh(merged);
            A.rock = &w.rock(a);
            ++S.castersGeneration;
            mSync.assetsUploaded = true;
        }
        if (A.images != &w.rockMaps(a)) {
            A.maps = gpu::uploadMaterial(w.rockMaps(a));
            A.images = &w.rockMaps(a);
            mSync.assetsUploaded = true;
        }
        const RockAsset& rock = w.rock(a);
        S.rockLods.count[a] = std::min(int(A.lodIndexCount.size()), kMaxRockLods);
        S.rockLods.relativeError[a].fill(0.f);
        for (size_t l = 0; l < rock.lodErrors.size() && l < size_t(kMaxRockLods); ++l)
            S.rockLods.relativeError[a][l] = rock.lodErrors[l] / std::max(rock.radius, 1e-9f);
    }
    if (all || S.terrainAsset != w.terrain()) {
        if (w.terrain()) S.terrain.upload(*w.terrain(), w.scene().terrain.textureTiling);
        else S.terrain.clear();
        ++S.terrainGeneration;
        mSync.assetsUploaded = true;
    }
    S.terrain.setTextureTiling(w.scene().terrain.textureTiling);
    if (w.terrain() && (all || S.terrainMapsAsset != &w.terrainMaps())) {
        S.terrainMaps = gpu::uploadMaterial(w.terrainMaps());
        mSync.assetsUploaded = true;
    }
    if (all || S.presetMapsAsset != &w.presetMaps()) {
        S.uploadPresetMaps(w.presetMaps());
        mSync.assetsUploaded = true;
    }
    const gpu::InstanceBuffer::SyncResult r = S.instances.sync(w, changes);
    if (r.castersChanged) ++S.castersGeneration;
    mSync.rowsPacked = r.rowsPacked;
    mSync.bytesUploaded = r.bytesUploaded;
    mSync.bufferRecreated = r.recreated;
    S.world = &w;
    S.revision = w.revision();
    S.terrainAsset = w.terrain();
    S.terrainMapsAsset = &w.terrainMaps();
    S.presetMapsAsset = &w.presetMaps();
    return okStatus();
}

// [SECTION] The frame
Status Renderer::render(const World& w, const Camera& cam, const RenderOptions& o, RenderTarget& target) {
    if (Status s = sync(w); !s) return s;
    State& S = *mState;
    RenderTarget::Impl& T = target.impl();
    if (T.window && T.context) {
        const glm::ivec2 size = T.context->framebufferSize();
        if (Status s = T.ensure(std::max(size.x, 1), std::max(size.y, 1), T.samples); !s) return s;
    }
    const int width = T.width, height = T.height;
    const Scene& scene = w.evaluated();

    const glm::vec3 sunDir = glm::normalize(scene.sun.direction);
    const bool shadows = o.shadows && sunDir.y > 0.f;
    const std::vector<glm::vec3>& shelterDirs = S.instances.shelterDirections();
    const bool shelter = o.shelter && S.instances.shelterInUse() && !shelterDirs.empty() && o.shading == ShadingModel::Deposit;
    ShaderVariant rockVariant{.model = o.shading, .dropShadow = o.dropShadow, .merged = o.merged, .shelter = shelter, .sunShadows = shadows};
    const unsigned used = S.instances.mappingsInUse();
    rockVariant.mapping = o.mapping >= 0 ? std::min(o.mapping, 2) : used == 2u ? 1 : used == 3u ? 2 : 0;
    ShaderVariant terrainVariant = rockVariant;
    terrainVariant.terrain = true;
    terrainVariant.mapping = o.mapping >= 0 ? std::min(o.mapping, 2) : S.instances.terrainMapping();
    Result<GLuint> prog = S.program(rockVariant);
    if (!prog) return prog.takeError();
    ShaderVariant coarseVariant = rockVariant;
    coarseVariant.pixelParams = true;
    GLuint rockPrograms[gpu::kRockSlots];
    for (int l = 0; l < kMaxRockLods; ++l) rockPrograms[l] = *prog;
    ShaderVariant impostorVariant = rockVariant;
    impostorVariant.impostor = true;
    Result<GLuint> impostorProg = S.program(impostorVariant);
    if (!impostorProg) return impostorProg.takeError();
    rockPrograms[gpu::kImpostorSlot] = *impostorProg;
    if (o.pixelParamsFromLod < kMaxRockLods) {
        Result<GLuint> coarse = S.program(coarseVariant);
        if (!coarse) return coarse.takeError();
        for (int l = std::max(o.pixelParamsFromLod, 0); l < kMaxRockLods; ++l) rockPrograms[l] = *coarse;
    }
    Result<GLuint> terrainProg = S.program(terrainVariant);
    if (!terrainProg) return terrainProg.takeError();

    gpu::Frame f{};
    f.view = glm::lookAt(cam.position, cam.target, glm::vec3(0, 1, 0));
    if (std::fabs(glm::normalize(cam.target - cam.position).y) > 0.999f)
        f.view = glm::lookAt(cam.position, cam.target, glm::vec3(0, 0, -1));  // looking straight down/up
    const float aspect = float(width) / float(height);
    f.proj = glm::perspective(glm::radians(cam.fov), aspect, cam.nearPlane, cam.farPlane);
    f.viewProj = f.proj * f.view;
    f.cameraPos = glm::vec4(cam.position, 1.f);
    f.sunDirection = glm::vec4(sunDir, 0.f);
    f.sunColor = glm::vec4(scene.sun.color * scene.sun.intensity, 0.f);
    f.skyColor = glm::vec4(scene.sky.color * scene.sky.intensity, 0.f);
    f.groundColor = glm::vec4(scene.sky.groundColor * scene.sky.intensity, 0.f);
    f.options = glm::ivec4(int(o.view), shadows ? 1 : 0, int(S.instances.capacity()), 0);

    mStats = {};
    mStats.variant = rockVariant.name();
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, S.frameUbo.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, S.instances.buffer());
    S.terrain.bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glFrontFace(GL_CCW);
    glDisable(GL_FRAMEBUFFER_SRGB);  // linear RGBA16F target: sRGB happens on output

    // Culling on the GPU (GpuCull.h) where the driver has gl_BaseInstance: the rows' spheres go
    // up with the edits that moved them, and the depth passes cull there too.
    const bool gpuCull = o.gpuCull && gpu::GpuCull::supported() && std::max<size_t>(S.assets.size(), 1) * gpu::kRockSlots <= 1024;
    S.gpuCullThisFrame = gpuCull;
    if (gpuCull) {
        S.cull.sync(S.instances, S.hiddenRows, S.hiddenChanged);
        S.hiddenChanged = false;
    }
    mStats.gpuCulled = gpuCull;

    // Depth maps: re-rendered only when their direction, placement or casters changed. The frame
    // block goes up first (the depth programs read the instance columns through it).
    glNamedBufferSubData(S.frameUbo.id(), 0, sizeof f, &f);
    if (shadows) {
        S.ensureShadowMap(std::clamp(o.shadowMapSize, 256, 8192));
        const gpu::DirectionalFit fit = gpu::fitDirectional(sunDir, o.shadowDistance, S.shadowSize, cam, f.view, aspect, S.terrain);
        f.shadowViewProj = fit.viewProj;
        f.shadowParams = glm::vec4(1.f / float(S.shadowSize), 1.5f * fit.texel, 0.0005f, 0.75f);
        if (!S.shadowCache.matches(fit.viewProj, S.castersGeneration, S.terrainGeneration, sunDir) &&
            !(o.keepDepthMaps && S.shadowCache.sameView(fit.viewProj, S.terrainGeneration, sunDir))) {
            const int d = gpu::renderDepthPass(S, fit.viewProj, fit.texel, S.shadowFbo.id(), S.shadowSize, true);
            mStats.shadowDrawCalls = d;
            mStats.drawCalls += d;
            mStats.shadowRefreshed = true;
            S.shadowCache.set(fit.viewProj, S.castersGeneration, S.terrainGeneration, sunDir);
        }
    }
    if (shelter) {
        S.ensureShelterMaps(std::clamp(o.shelterMapSize, 64, 8192));
        for (size_t k = 0; k < shelterDirs.size(); ++k) {
            const gpu::DirectionalFit fit = gpu::fitDirectional(shelterDirs[k], o.shelterDistance, S.shelterSize, cam, f.view, aspect, S.terrain);
            f.shelterViewProj[k] = fit.viewProj;
            f.shelterParams[k] = glm::vec4(1.f / float(S.shelterSize), 1.f * fit.texel, 0.0002f, 0.f);
            // Only rocks cast: a heightfield has no overhangs, and its LOD would shelter its own crests.
            if (S.shelterCache[k].matches(fit.viewProj, S.castersGeneration, 0, shelterDirs[k])) continue;
            if (o.keepDepthMaps && S.shelterCache[k].sameView(fit.viewProj, 0, shelterDirs[k])) continue;
            const DepthMapCache& c = S.shelterCache[k];
            if (o.shelterAngleStep > 0.f && c.valid && (c.casters == S.castersGeneration || o.keepDepthMaps) &&
                glm::dot(glm::normalize(c.direction), glm::normalize(shelterDirs[k])) > std::cos(glm::radians(o.shelterAngleStep))) {
                // Close enough: the map as it was rendered, read through its own projection.
                f.shelterViewProj[k] = c.viewProj;
                f.shelterParams[k] = glm::vec4(1.f / float(S.shelterSize), 1.f * c.texel, 0.0002f, 0.f);
                continue;
            }
            mStats.drawCalls += gpu::renderDepthPass(S, fit.viewProj, fit.texel, S.shelterFbo[k].id(), S.shelterSize, false);
            S.shelterCache[k].set(fit.viewProj, S.castersGeneration, 0, shelterDirs[k]);
            S.shelterCache[k].texel = fit.texel;
            ++mStats.shelterRefreshed;
        }
    }
    mStats.shelterMaps = shelter ? int(shelterDirs.size()) : 0;
    glNamedBufferSubData(S.frameUbo.id(), 0, sizeof f, &f);

    // The view: rocks by projected size, terrain chunks by distance.
    const float pixelsPerRadian = 0.5f * float(height) / std::tan(glm::radians(cam.fov) * 0.5f);
    auto rockLod = [&](const glm::vec4& s, size_t asset) { return gpu::rockLodOnScreen(S.rockLods, s, asset, cam.position, pixelsPerRadian, o); };
    auto chunkLod = [&](const gpu::TerrainChunk& c) {
        return gpu::terrainLodOnScreen(c, cam.position, pixelsPerRadian, float(kTerrainChunkQuads) * S.terrain.spacing(), o.lodScale);
    };
    const gpu::Frustum frustum(f.viewProj);
    std::vector<uint32_t> visible;
    gpu::RockGroups groups;
    if (!gpuCull) {
        gpu::selectInstances(S.instances.spheres(), S.instances.assets(), S.rockLods, frustum, o.cull, rockLod, visible, groups, &S.hiddenRows);
        if (Status st = S.ensureImpostors(groups); !st) return st;
    }
    std::vector<glm::ivec4> chunkList;
    size_t chunkCounts[kTerrainLodCount] = {};
    if (S.terrain.has()) gpu::selectChunks(S.terrain.chunks(), S.terrain.side(), frustum, o.cull, chunkLod, chunkList, chunkCounts, &cam.position);
    S.raySource = glm::vec4(cam.position, 1.f);
    S.pixelsPerRadian = pixelsPerRadian;
    S.impostorFade = glm::vec2(gpu::impostorSwitchPerMetre(pixelsPerRadian, o), std::max(o.impostorFade, 0.f));
    if (!gpuCull) S.visible.upload(visible.data(), visible.size() * sizeof(uint32_t));
    S.chunks.upload(chunkList.data(), chunkList.size() * sizeof(glm::ivec4));
    if (!gpuCull) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, S.visible.buffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, S.chunks.buffer.id());

    if (!S.shelterMaps) S.ensureShelterMaps(64);  // a valid binding when off
    if (!S.shadowMap) S.ensureShadowMap(256);
    glBindTextureUnit(12, S.shelterMaps.id());
    glBindTextureUnit(11, S.shadowMap.id());

    glBindFramebuffer(GL_FRAMEBUFFER, T.drawFbo());
    glViewport(0, 0, width, height);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glm::vec4 clear = o.view == DebugView::Shaded ? glm::vec4(scene.sky.background, 1.f) : glm::vec4(0.f, 0.f, 0.f, 0.f);
    glClearNamedFramebufferfv(T.drawFbo(), GL_COLOR, 0, glm::value_ptr(clear));
    float one = 1.f;
    glClearNamedFramebufferfv(T.drawFbo(), GL_DEPTH, 0, &one);

    if (S.pipelineQueries < 0) S.pipelineQueries = epoxy_has_gl_extension("GL_ARB_pipeline_statistics_query") ? 1 : 0;
    const bool counting = o.pipelineStats && S.pipelineQueries == 1;
    if (S.terrain.has()) {
        gpu::bindMaterial(S.terrainMaps, o.merged, S.depositArrays);
        if (counting) S.terrainQuery.begin();
        mStats.drawCalls += S.terrain.draw(*terrainProg, S.instances.terrainRow(), chunkCounts, 0);
        if (counting) S.terrainQuery.end();
        for (int l = 0; l < kTerrainLodCount; ++l) {
            mStats.terrainChunks += chunkCounts[l];
            mStats.triangles += chunkCounts[l] * S.terrain.trianglesOfLod(l);
        }
    }
    size_t entries = visible.size();
    if (gpuCull) {
        // The terrain is in the depth buffer now: its pyramid hides the rocks behind it.
        gpu::CullView v{.viewProj = f.viewProj, .eye = cam.position, .forward = glm::normalize(cam.target - cam.position),
                        .nearPlane = cam.nearPlane, .cull = o.cull, .hidden = true, .occlusion = o.occlusion && o.cull && S.terrain.has(),
                        .pixelsPerRadian = pixelsPerRadian, .errorPixels = o.rockErrorPixels / std::max(o.lodScale, 1e-3f),
                        .minPixels = o.minPixels, .switchPerMetre = S.impostorFade.x, .fadeBand = S.impostorFade.y, .forceLod = o.forceRockLod};
        if (Status st = S.cullOnGpu(v, T, groups, mStats.occluded); !st) return st;
        for (size_t c : groups.counts) entries += c;
    }
    if (entries > 0) {
        if (counting) S.rockQuery.begin();
        mStats.drawCalls += gpuCull ? S.drawRocksIndirect(rockPrograms, groups, S.cull.main, &mStats.triangles, &o.merged)
                                    : S.drawRocks(rockPrograms, groups, 0, &mStats.triangles, &o.merged);
        if (counting) S.rockQuery.end();
        const int fromLod = std::max(o.pixelParamsFromLod, 0);
        bool coarse = false;
        for (int l = fromLod; l < kMaxRockLods; ++l) coarse |= groups.lodTotal(l) > 0;
        if (coarse)
            mStats.variant += "; LOD " + std::to_string(fromLod) + "+: params per pixel";
    }
    mStats.instances = entries - groups.both;  // (a rock in the cross-fade is drawn twice, counted once)
    mStats.culled = S.instances.rockCount() - mStats.instances;
    for (int l = 0; l < kMaxRockLods; ++l) mStats.lodInstances[l] = groups.lodTotal(l);
    mStats.impostorInstances = groups.lodTotal(gpu::kImpostorSlot);
    if (counting) {
        S.terrainQuery.read(mStats.terrainCounts);
        S.rockQuery.read(mStats.rockCounts);
        mStats.pipelineCounted = true;
    }
    glBindVertexArray(0);
    T.resolve();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (T.window) return present(target, scene.render.exposure, scene.render.tonemap, &target);
    if (GLenum err = glGetError(); err != GL_NO_ERROR) {
        char b[16];
        std::snprintf(b, sizeof b, "%04X", err);
        return makeError(std::string("GL: error 0x") + b + " while rendering");
    }
    return okStatus();
}

void Renderer::finish() { glFinish(); }

// [SECTION] Output
Result<Image> Renderer::readPixels(RenderTarget& target) {
    RenderTarget::Impl& T = target.impl();
    const int w = T.width, h = T.height;
    Image img(w, h, 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, T.resolveFbo.id());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    std::vector<float> raw(size_t(w) * size_t(h) * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, raw.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    if (GLenum err = glGetError(); err != GL_NO_ERROR) {
        char b[16];
        std::snprintf(b, sizeof b, "%04X", err);
        return makeError(std::string("GL: error 0x") + b + " while reading the render back");
    }
    // GL rows are bottom-up; images are top-down.
    const size_t row = size_t(w) * 4;
    for (int y = 0; y < h; ++y) std::memcpy(&img.pixels[size_t(y) * row], &raw[size_t(h - 1 - y) * row], row * sizeof(float));
    return img;
}

Result<Image> Renderer::renderImage(const World& w, const Camera& cam, const RenderOptions& o) {
    State& S = *mState;
    const Scene& scene = w.evaluated();
    const int width = o.width > 0 ? o.width : scene.render.width;
    const int height = o.height > 0 ? o.height : scene.render.height;
    const int samples = o.samples > 0 ? o.samples : scene.render.samples;
    if (!S.scratch) {
        Result<std::unique_ptr<RenderTarget>> t = RenderTarget::create(width, height, samples);
        if (!t) return t.takeError();
        S.scratch = std::move(*t);
    } else if (Status s = S.scratch->resize(width, height, samples); !s) {
        return s.takeError();
    }
    if (Status s = render(w, cam, o, *S.scratch); !s) return s.takeError();
    return readPixels(*S.scratch);
}

void Renderer::setHiddenRows(std::vector<uint8_t> hidden) {
    if (hidden != mState->hiddenRows) mState->hiddenChanged = true;
    mState->hiddenRows = std::move(hidden);
}

void Renderer::clearWindow(int width, int height, float r, float g, float b) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(r, g, b, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
}

Status Renderer::present(RenderTarget& from, float exposure, Tonemap op, RenderTarget* window) {
    State& S = *mState;
    RenderTarget::Impl& F = from.impl();
    Result<unsigned> p = S.shaders.program("present.vert", "present.frag", {});
    if (!p) return p.takeError();
    GLuint fbo = 0;
    int w = F.width, h = F.height;
    if (window) {
        const glm::ivec2 size = window->impl().context ? window->impl().context->framebufferSize() : glm::ivec2(w, h);
        w = size.x, h = size.y;
    } else {
        F.ensureDisplay();
        fbo = F.displayFbo.id();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_FRAMEBUFFER_SRGB);  // the display texture (and the window) encode sRGB on write
    glUseProgram(*p);
    glUniform1f(glGetUniformLocation(*p, "uExposure"), exposure);
    glUniform1i(glGetUniformLocation(*p, "uTonemap"), op == Tonemap::Aces ? 1 : 0);
    glBindTextureUnit(0, F.resolveColor.id());
    glBindVertexArray(S.emptyVao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return okStatus();
}

size_t gpuBytesPerInstance() { return size_t(gpu::vec4PerRow()) * sizeof(glm::vec4) + sizeof(glm::vec4) + 2 * sizeof(uint32_t) + 2 * sizeof(uint32_t); }

}  // namespace scree
