#include "render/GpuCull.h"

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>

namespace scree::gpu {

namespace {
constexpr GLuint kLocal = 64;       // cull.comp's workgroup
constexpr size_t kMaxGroups = 1024; // cull.comp's MAX_GROUPS
constexpr GLuint kPyramidUnit = 20;

// A buffer of at least `bytes` (recreated, contents lost, when it must grow).
void ensure(gl::Buffer& b, size_t& capacity, size_t bytes) {
    if (b && bytes <= capacity) return;
    capacity = std::max<size_t>(bytes, 256) * 5 / 4;
    b = gl::createBuffer();
    glNamedBufferData(b.id(), GLsizeiptr(capacity), nullptr, GL_DYNAMIC_DRAW);
}
void upload(gl::Buffer& b, const void* data, size_t bytes) {
    if (!b) b = gl::createBuffer();
    glNamedBufferData(b.id(), GLsizeiptr(std::max<size_t>(bytes, 16)), nullptr, GL_DYNAMIC_DRAW);
    if (bytes) glNamedBufferSubData(b.id(), 0, GLsizeiptr(bytes), data);
}
GLint loc(GLuint p, const char* name) { return glGetUniformLocation(p, name); }
}  // namespace

bool GpuCull::supported() {
    static const bool yes = epoxy_has_gl_extension("GL_ARB_shader_draw_parameters");
    return yes;
}

void GpuCull::sync(InstanceBuffer& rows, const std::vector<uint8_t>& hidden, bool hiddenChanged) {
    size_t b = 0, e = 0;
    rows.takeSphereChanges(b, e);
    const size_t n = rows.rockCount();
    const bool grow = !mSpheres || n > mCapacity;
    if (grow) {
        mCapacity = std::max<size_t>(n + n / 16, 256);
        mSpheres = gl::createBuffer();
        glNamedBufferData(mSpheres.id(), GLsizeiptr(mCapacity * sizeof(glm::vec4)), nullptr, GL_DYNAMIC_DRAW);
        mMeta = gl::createBuffer();
        glNamedBufferData(mMeta.id(), GLsizeiptr(mCapacity * sizeof(uint32_t)), nullptr, GL_DYNAMIC_DRAW);
        b = 0, e = n;
    }
    mRows = n;
    if (b < e)
        glNamedBufferSubData(mSpheres.id(), GLintptr(b * sizeof(glm::vec4)), GLsizeiptr((e - b) * sizeof(glm::vec4)), &rows.spheres()[b]);
    if (hiddenChanged) b = 0, e = n;  // the flags ride with the assets
    if (b < e) {
        std::vector<uint32_t> meta(e - b);
        for (size_t r = b; r < e; ++r)
            meta[r - b] = uint32_t(rows.assets()[r]) | (r < hidden.size() && hidden[r] ? 0x80000000u : 0u);
        glNamedBufferSubData(mMeta.id(), GLintptr(b * sizeof(uint32_t)), GLsizeiptr(meta.size() * sizeof(uint32_t)), meta.data());
    }
}

Status GpuCull::buildPyramid(ShaderLibrary& shaders, const RenderTarget::Impl& T) {
    const bool ms = T.samples > 1;
    Result<unsigned> first = shaders.computeProgram("hiz.comp", {ms ? "FROM_DEPTH_MS" : "FROM_DEPTH"});
    if (!first) return first.takeError();
    Result<unsigned> reduce = shaders.computeProgram("hiz.comp", {});
    if (!reduce) return reduce.takeError();
    const int w0 = std::max(T.width / 2, 1), h0 = std::max(T.height / 2, 1);
    if (!mPyramid || w0 != mPyramidW || h0 != mPyramidH) {
        mPyramidW = w0, mPyramidH = h0;
        mLevels = 1;
        for (int m = std::max(w0, h0); m > 1; m /= 2) ++mLevels;
        mPyramid = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(mPyramid.id(), mLevels, GL_R32F, w0, h0);
        glTextureParameteri(mPyramid.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        glTextureParameteri(mPyramid.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    mViewW = T.width, mViewH = T.height;
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    glUseProgram(*first);
    glBindTextureUnit(kPyramidUnit, T.depth.id());
    glUniform1i(loc(*first, "uDepth"), GLint(kPyramidUnit));
    glUniform1i(loc(*first, "uSamples"), T.samples);
    glUniform2i(loc(*first, "uInSize"), T.width, T.height);
    glBindImageTexture(1, mPyramid.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glDispatchCompute(GLuint(w0 + 7) / 8, GLuint(h0 + 7) / 8, 1);
    int w = w0, h = h0;
    glUseProgram(*reduce);
    for (int l = 1; l < mLevels; ++l) {
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        const int nw = std::max(w / 2, 1), nh = std::max(h / 2, 1);
        glUniform2i(loc(*reduce, "uInSize"), w, h);
        glBindImageTexture(0, mPyramid.id(), l - 1, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
        glBindImageTexture(1, mPyramid.id(), l, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
        glDispatchCompute(GLuint(nw + 7) / 8, GLuint(nh + 7) / 8, 1);
        w = nw, h = nh;
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    glBindTextureUnit(kPyramidUnit, 0);
    return okStatus();
}

Result<RockGroups> GpuCull::run(ShaderLibrary& shaders, const CullView& v, const std::vector<CullAsset>& assets, CullOutput& out,
                                size_t* occluded) {
    const size_t A = std::max<size_t>(assets.size(), 1), G = A * size_t(kRockSlots);
    if (G > kMaxGroups) return makeError("GPU cull: " + std::to_string(A) + " assets is more than its groups hold");
    Result<unsigned> classify = shaders.computeProgram("cull.comp", {"CLASSIFY"});
    if (!classify) return classify.takeError();
    Result<unsigned> scan = shaders.computeProgram("cull.comp", {"SCAN"});
    if (!scan) return scan.takeError();
    Result<unsigned> scatter = shaders.computeProgram("cull.comp", {"SCATTER"});
    if (!scatter) return scatter.takeError();

    // Per asset its LOD errors (3 vec4), per group its index range.
    std::vector<glm::vec4> lods(A * 3, glm::vec4(0.f));
    std::vector<glm::uvec4> mesh(G, glm::uvec4(0u));
    for (size_t a = 0; a < assets.size(); ++a) {
        const CullAsset& c = assets[a];
        for (int l = 0; l < kMaxRockLods; ++l) lods[a * 3 + size_t(l / 4)][l % 4] = c.relativeError[size_t(l)];
        lods[a * 3 + 2].x = float(std::max(c.lodCount, 1));
        for (size_t l = 0; l < c.indexCount.size() && l < size_t(kMaxRockLods); ++l)
            mesh[a * kRockSlots + l] = glm::uvec4(GLuint(c.indexCount[l]), GLuint(c.firstIndex[l]), GLuint(c.baseVertex[l]), 0u);
    }
    if (assets.empty()) lods[2].x = 1.f;
    upload(mAssetLods, lods.data(), lods.size() * sizeof(glm::vec4));
    upload(mGroupMesh, mesh.data(), mesh.size() * sizeof(glm::uvec4));

    const size_t rows = mRows;
    const GLuint wgs = GLuint((rows + kLocal - 1) / kLocal);
    size_t codeCap = 0;
    if (mCodes) glGetNamedBufferParameteri64v(mCodes.id(), GL_BUFFER_SIZE, reinterpret_cast<GLint64*>(&codeCap));
    ensure(mCodes, codeCap, std::max<size_t>(rows, 1) * sizeof(uint32_t));
    ensure(mWgCounts, mWgCapacity, std::max<size_t>(wgs, 1) * (G + 2) * sizeof(uint32_t));
    ensure(out.visible, out.visibleCapacity, std::max<size_t>(2 * rows, 1) * sizeof(uint32_t));
    if (!out.commands || out.groups != G) {
        out.groups = G;
        out.commands = gl::createBuffer();
        glNamedBufferData(out.commands.id(), GLsizeiptr(G * 5 * sizeof(uint32_t)), nullptr, GL_DYNAMIC_DRAW);
        out.groupInfo = gl::createBuffer();
        glNamedBufferData(out.groupInfo.id(), GLsizeiptr((2 * G + 2) * sizeof(uint32_t)), nullptr, GL_DYNAMIC_DRAW);
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, mSpheres.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, mMeta.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, mAssetLods.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, mCodes.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 9, mWgCounts.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 10, out.groupInfo.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 11, out.commands.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 12, mGroupMesh.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, out.visible.id());
    auto common = [&](GLuint p) {
        glUseProgram(p);
        glUniform1ui(loc(p, "uRows"), GLuint(rows));
        glUniform1ui(loc(p, "uGroups"), GLuint(G));
        glUniform1ui(loc(p, "uAssets"), GLuint(A));
        glUniform1ui(loc(p, "uWorkgroups"), wgs);
    };

    const GLuint c = *classify;
    common(c);
    const Frustum frustum(v.viewProj);
    glUniform4fv(loc(c, "uPlanes"), 6, glm::value_ptr(frustum.planes[0]));
    glUniform3fv(loc(c, "uEye"), 1, glm::value_ptr(v.eye));
    glUniform1i(loc(c, "uMode"), v.screen ? 0 : 1);
    glUniform1i(loc(c, "uCull"), v.cull ? 1 : 0);
    glUniform1i(loc(c, "uHidden"), v.hidden ? 1 : 0);
    glUniform1f(loc(c, "uPixelsPerRadian"), v.pixelsPerRadian);
    glUniform1f(loc(c, "uErrorPixels"), v.errorPixels);
    glUniform1f(loc(c, "uMinPixels"), v.minPixels);
    glUniform1f(loc(c, "uSwitchPerMetre"), v.switchPerMetre);
    glUniform1f(loc(c, "uFadeBand"), v.fadeBand);
    glUniform1f(loc(c, "uTexel"), v.texel);
    glUniform1i(loc(c, "uForceLod"), v.forceLod);
    const bool occlusion = v.occlusion && mPyramid;
    glUniform1i(loc(c, "uOcclusion"), occlusion ? 1 : 0);
    glUniformMatrix4fv(loc(c, "uViewProj"), 1, GL_FALSE, glm::value_ptr(v.viewProj));
    glUniform3fv(loc(c, "uForward"), 1, glm::value_ptr(v.forward));
    glUniform1f(loc(c, "uNear"), v.nearPlane);
    glUniform2f(loc(c, "uViewport"), float(mViewW), float(mViewH));
    glUniform1i(loc(c, "uPyramidLevels"), mLevels);
    glUniform2i(loc(c, "uPyramidSize"), mPyramidW, mPyramidH);
    glUniform1i(loc(c, "uPyramid"), GLint(kPyramidUnit));
    glBindTextureUnit(kPyramidUnit, occlusion ? mPyramid.id() : 0);
    if (wgs) glDispatchCompute(wgs, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    common(*scan);
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    common(*scatter);
    if (wgs) glDispatchCompute(wgs, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    glBindTextureUnit(kPyramidUnit, 0);

    // The groups' totals: a few dozen bytes back, for the statistics and the impostor bake.
    std::vector<uint32_t> totals(G + 2, 0u);
    glGetNamedBufferSubData(out.groupInfo.id(), 0, GLsizeiptr(totals.size() * sizeof(uint32_t)), totals.data());
    RockGroups groups;
    groups.counts.assign(totals.begin(), totals.begin() + std::ptrdiff_t(G));
    groups.both = totals[G + 1];
    if (occluded) *occluded = totals[G];
    return groups;
}

}  // namespace scree::gpu

// [SECTION] The renderer's side: its assets as the cull sees them, and the indirect draws.
#include "render/RendererState.h"

namespace scree {

std::vector<gpu::CullAsset> Renderer::State::cullAssets() const {
    std::vector<gpu::CullAsset> out(assets.size());
    for (size_t a = 0; a < assets.size(); ++a) {
        gpu::CullAsset& c = out[a];
        if (a < rockLods.relativeError.size()) c.relativeError = rockLods.relativeError[a];
        c.lodCount = a < rockLods.count.size() ? rockLods.count[a] : 1;
        c.indexCount = assets[a].lodIndexCount;
        c.firstIndex = assets[a].lodFirstIndex;
        c.baseVertex = assets[a].lodBaseVertex;
    }
    return out;
}

Status Renderer::State::cullOnGpu(const gpu::CullView& v, RenderTarget::Impl& T, gpu::RockGroups& groups, size_t& occluded) {
    if (v.occlusion)
        if (Status st = cull.buildPyramid(shaders, T); !st) return st;
    Result<gpu::RockGroups> g = cull.run(shaders, v, cullAssets(), cull.main, &occluded);
    if (!g) return g.takeError();
    groups = std::move(*g);
    if (Status st = ensureImpostors(groups); !st) return st;
    // (a bake leaves its own framebuffer and state)
    glBindFramebuffer(GL_FRAMEBUFFER, T.drawFbo());
    glViewport(0, 0, T.width, T.height);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, cull.main.visible.id());
    return okStatus();
}

int Renderer::State::drawRocksIndirect(const GLuint programs[gpu::kRockSlots], const gpu::RockGroups& groups, const gpu::CullOutput& from,
                                       size_t* triangles, const bool* merged) const {
    constexpr size_t kStride = 5 * sizeof(uint32_t);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, from.commands.id());
    int draws = 0;
    for (size_t a = 0; a < groups.assets() && a < assets.size(); ++a) {
        const Asset& A = assets[a];
        if (groups.assetTotal(a) == 0) continue;
        if (merged) gpu::bindMaterial(A.maps, *merged, depositArrays);
        glBindVertexArray(A.mesh.vao.id());
        const int lods = std::min(int(A.lodIndexCount.size()), kMaxRockLods);
        for (int l = 0; l < lods;) {
            if (groups.count(a, l) == 0) {
                ++l;
                continue;
            }
            // A run of slots drawn by the same program, up to its last non-empty one.
            int end = l + 1;
            for (int k = l + 1; k < lods && programs[k] == programs[l]; ++k)
                if (groups.count(a, k) > 0) end = k + 1;
            const GLuint p = programs[l];
            glUseProgram(p);
            glUniform1i(glGetUniformLocation(p, "uVisibleBase"), 0);
            glUniform1f(glGetUniformLocation(p, "uImpostorRadius"), A.rock ? A.rock->radius : 1.f);
            glUniform2f(glGetUniformLocation(p, "uImpostorFade"), impostorFade.x, impostorFade.y);
            glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT,
                                        reinterpret_cast<const void*>((a * gpu::kRockSlots + size_t(l)) * kStride), end - l, GLsizei(kStride));
            for (int k = l; k < end && triangles; ++k) *triangles += size_t(A.lodIndexCount[size_t(k)] / 3) * groups.count(a, k);
            ++draws;
            l = end;
        }
        if (groups.count(a, gpu::kImpostorSlot) > 0 && A.impostor.baked && programs[gpu::kImpostorSlot]) {
            const GLuint ip = programs[gpu::kImpostorSlot];
            glUseProgram(ip);
            gpu::bindImpostor(A.impostor, ip, raySource, pixelsPerRadian);
            glUniform2f(glGetUniformLocation(ip, "uImpostorFade"), impostorFade.x, impostorFade.y);
            glUniform1i(glGetUniformLocation(ip, "uVisibleBase"), 0);
            glBindVertexArray(emptyVao.id());
            glDrawArraysIndirect(GL_TRIANGLE_STRIP, reinterpret_cast<const void*>((a * gpu::kRockSlots + gpu::kImpostorSlot) * kStride));
            if (triangles) *triangles += 2 * groups.count(a, gpu::kImpostorSlot);
            ++draws;
        }
    }
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    return draws;
}

}  // namespace scree
