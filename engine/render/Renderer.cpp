#include "render/Renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/FileIO.h"
#include "render/FillBench.h"
#include "render/GlObjects.h"
#include "render/ShaderLibrary.h"

namespace scree {

// [SECTION] GPU layouts (mirror shaders/common.glsl)
namespace {
struct FrameGpu {
    glm::mat4 view, proj, viewProj;
    glm::vec4 cameraPos, sunDirection, sunColor, skyColor, groundColor;
    glm::ivec4 options;
    glm::mat4 shadowViewProj;
    glm::vec4 shadowParams;
    glm::mat4 shelterViewProj[kMaxShelterMaps];
    glm::vec4 shelterParams[kMaxShelterMaps];
};
static_assert(sizeof(FrameGpu) == 4 * 64 + 7 * 16 + kMaxShelterMaps * (64 + 16));

struct InstanceGpu {
    glm::mat4 model, normalMatrix;
    glm::vec4 coverage, direction, shadowColor, rimLight, rimLightDeposit, gloss;
    glm::vec4 depositXform, depositOffset, depositColor, packedColor, shelter;
};
static_assert(sizeof(InstanceGpu) == 2 * 64 + 11 * 16 && sizeof(InstanceGpu) == kInstanceBlockBytes);

// preset: texture array layer; packedColor: the preset's colouriser for the merged form.
InstanceGpu packInstance(const glm::mat4& model, const DepositParams& p, int preset, DepositMapping mapping,
                         const glm::vec3& packedColor, int shelterMap) {
    InstanceGpu g;
    g.model = model;
    g.normalMatrix = glm::mat4(glm::inverseTranspose(glm::mat3(model)));
    g.coverage = {p.coverage, p.transition, p.thickness, p.shadowWidth};
    glm::vec3 d = glm::length(p.direction) > 1e-6f ? glm::normalize(p.direction) : glm::vec3(0, 1, 0);
    g.direction = {d, float(p.profile)};
    g.shadowColor = {p.shadowColor, p.rimPower};
    g.rimLight = {p.rimLight, p.specularStrength};
    g.rimLightDeposit = {p.rimLightDeposit, p.specularDepositStrength};
    g.gloss = {p.glossiness, p.glossinessDeposit, p.normalDepositStrength, p.crevice};
    const float a = glm::radians(p.textureRotation);
    g.depositXform = {p.depositTiling * std::cos(a), p.depositTiling * std::sin(a), std::cos(a), std::sin(a)};
    g.depositOffset = {p.textureOffset, p.detailTiling, float(preset)};
    g.depositColor = {p.depositColor, mapping == DepositMapping::Triplanar ? 1.f : 0.f};
    g.packedColor = {p.depositColor * packedColor, 0.f};
    g.shelter = {float(shelterMap), p.shelter, 0.f, 0.f};
    return g;
}

struct GpuMesh {
    gl::VertexArray vao;
    gl::Buffer vbo, ibo;
    GLsizei indexCount = 0;
};

GpuMesh uploadMesh(const TriMesh& m) {
    GpuMesh g;
    g.vao = gl::createVertexArray();
    g.vbo = gl::createBuffer();
    g.ibo = gl::createBuffer();
    glNamedBufferStorage(g.vbo.id(), GLsizeiptr(m.vertices.size() * sizeof(Vertex)), m.vertices.data(), 0);
    glNamedBufferStorage(g.ibo.id(), GLsizeiptr(m.indices.size() * sizeof(uint32_t)), m.indices.data(), 0);
    GLuint vao = g.vao.id();
    glVertexArrayVertexBuffer(vao, 0, g.vbo.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(vao, g.ibo.id());
    auto attr = [&](GLuint loc, GLint n, size_t offset) {
        glEnableVertexArrayAttrib(vao, loc);
        glVertexArrayAttribFormat(vao, loc, n, GL_FLOAT, GL_FALSE, GLuint(offset));
        glVertexArrayAttribBinding(vao, loc, 0);
    };
    attr(0, 3, offsetof(Vertex, position));
    attr(1, 3, offsetof(Vertex, normal));
    attr(2, 4, offsetof(Vertex, tangent));
    attr(3, 2, offsetof(Vertex, uv));
    g.indexCount = GLsizei(m.indices.size());
    return g;
}

// A mipmapped, repeating 8-bit texture: GL_TEXTURE_2D from one image, or GL_TEXTURE_2D_ARRAY
// with one layer per image (all the size and channel count of the first).
gl::Texture uploadImages(GLenum target, const std::vector<const Image*>& layers, bool srgb) {
    const Image& first = *layers.front();
    GLenum internal, format;
    switch (first.channels) {
        case 1: internal = GL_R8; format = GL_RED; break;
        case 2: internal = GL_RG8; format = GL_RG; break;
        case 3: internal = srgb ? GL_SRGB8 : GL_RGB8; format = GL_RGB; break;
        default: internal = srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8; format = GL_RGBA; break;
    }
    int levels = 1;
    for (int s = std::max(first.width, first.height); s > 1; s >>= 1) ++levels;
    gl::Texture t = gl::createTexture(target);
    if (target == GL_TEXTURE_2D_ARRAY) glTextureStorage3D(t.id(), levels, internal, first.width, first.height, GLsizei(layers.size()));
    else glTextureStorage2D(t.id(), levels, internal, first.width, first.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    std::vector<uint8_t> bytes;
    for (size_t l = 0; l < layers.size(); ++l) {
        const Image& img = *layers[l];
        bytes.resize(img.pixels.size());
        for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = uint8_t(std::lround(std::clamp(img.pixels[i], 0.f, 1.f) * 255.f));
        if (target == GL_TEXTURE_2D_ARRAY)
            glTextureSubImage3D(t.id(), 0, 0, 0, GLint(l), img.width, img.height, 1, format, GL_UNSIGNED_BYTE, bytes.data());
        else
            glTextureSubImage2D(t.id(), 0, 0, 0, img.width, img.height, format, GL_UNSIGNED_BYTE, bytes.data());
    }
    glGenerateTextureMipmap(t.id());
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    // Anisotropic filtering is left off: llvmpipe's implementation costs tens of fetches per
    // sample (a 64x64 frame took minutes), and goldens must not depend on a GPU's own choice.
    return t;
}
gl::Texture uploadTexture(const Image& img, bool srgb) { return uploadImages(GL_TEXTURE_2D, {&img}, srgb); }

struct GpuMaterial {
    gl::Texture maps[6];    // diffuse, specular, normal, cavity, detail diffuse, detail normal
    gl::Texture packed[3];  // diffuse+specular, normal+cavity, detail normal+detail diffuse
};

GpuMaterial uploadMaterial(const MaterialImages& m) {
    GpuMaterial g;
    g.maps[0] = uploadTexture(m.diffuse, true);
    g.maps[1] = uploadTexture(m.specular, false);
    g.maps[2] = uploadTexture(m.normal, false);
    g.maps[3] = uploadTexture(m.cavity, false);
    g.maps[4] = uploadTexture(m.detailDiffuse, false);
    g.maps[5] = uploadTexture(m.detailNormal, false);
    g.packed[0] = uploadTexture(m.diffuseSpecular, true);  // sRGB colour; alpha stays linear
    g.packed[1] = uploadTexture(m.normalCavity, false);
    g.packed[2] = uploadTexture(m.detailPacked, false);
    return g;
}

// A depth texture (array) for the shadow and shelter passes: compare mode, bilinear PCF.
gl::Texture makeDepthTexture(GLenum target, int size, int layers) {
    gl::Texture t = gl::createTexture(target);
    if (target == GL_TEXTURE_2D_ARRAY) glTextureStorage3D(t.id(), 1, GL_DEPTH_COMPONENT32F, size, size, layers);
    else glTextureStorage2D(t.id(), 1, GL_DEPTH_COMPONENT32F, size, size);
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(t.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    return t;
}

// An offscreen target: MSAA colour (RGBA16F) + depth, resolved into a single-sample RGBA16F.
struct Target {
    int width = 0, height = 0, samples = 0;
    gl::Framebuffer msFbo, resolveFbo;
    gl::Renderbuffer msColor, depth;
    gl::Texture resolveColor;

    void ensure(int w, int h, int s) {
        if (w == width && h == height && s == samples) return;
        *this = Target{};
        width = w;
        height = h;
        samples = s;
        resolveFbo = gl::createFramebuffer();
        resolveColor = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(resolveColor.id(), 1, GL_RGBA16F, w, h);
        glNamedFramebufferTexture(resolveFbo.id(), GL_COLOR_ATTACHMENT0, resolveColor.id(), 0);
        depth = gl::createRenderbuffer();
        if (s > 1) {
            msFbo = gl::createFramebuffer();
            msColor = gl::createRenderbuffer();
            glNamedRenderbufferStorageMultisample(msColor.id(), s, GL_RGBA16F, w, h);
            glNamedRenderbufferStorageMultisample(depth.id(), s, GL_DEPTH_COMPONENT24, w, h);
            glNamedFramebufferRenderbuffer(msFbo.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msColor.id());
            glNamedFramebufferRenderbuffer(msFbo.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
        } else {
            glNamedRenderbufferStorage(depth.id(), GL_DEPTH_COMPONENT24, w, h);
            glNamedFramebufferRenderbuffer(resolveFbo.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
        }
    }
    GLuint drawFbo() const { return samples > 1 ? msFbo.id() : resolveFbo.id(); }
    void resolve() const {
        if (samples > 1)
            glBlitNamedFramebuffer(msFbo.id(), resolveFbo.id(), 0, 0, width, height, 0, 0, width, height,
                                   GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
};

}  // namespace

// [SECTION] Culling and LOD helpers
namespace {

struct Frustum {
    glm::vec4 planes[6];  // inside: dot(plane.xyz, p) + plane.w >= 0
    explicit Frustum(const glm::mat4& m) {
        glm::mat4 t = glm::transpose(m);
        planes[0] = t[3] + t[0];
        planes[1] = t[3] - t[0];
        planes[2] = t[3] + t[1];
        planes[3] = t[3] - t[1];
        planes[4] = t[3] + t[2];
        planes[5] = t[3] - t[2];
        for (glm::vec4& p : planes) p /= glm::length(glm::vec3(p));
    }
    bool sphere(const glm::vec3& c, float r) const {
        for (const glm::vec4& p : planes)
            if (glm::dot(glm::vec3(p), c) + p.w < -r) return false;
        return true;
    }
    bool box(const glm::vec3& lo, const glm::vec3& hi) const {
        for (const glm::vec4& p : planes) {
            glm::vec3 v(p.x >= 0 ? hi.x : lo.x, p.y >= 0 ? hi.y : lo.y, p.z >= 0 ? hi.z : lo.z);
            if (glm::dot(glm::vec3(p), v) + p.w < 0) return false;
        }
        return true;
    }
};

// A terrain patch: (Q+1)² grid vertices then a skirt copy of the border, as (i, j, skirt).
struct PatchMesh {
    gl::VertexArray vao;
    gl::Buffer vbo, ibo;
    GLsizei indexCount = 0;
};

PatchMesh makePatch(int q) {
    std::vector<glm::vec3> v;
    std::vector<uint32_t> idx;
    for (int j = 0; j <= q; ++j)
        for (int i = 0; i <= q; ++i) v.push_back({float(i), float(j), 0.f});
    auto id = [&](int i, int j) { return uint32_t(j * (q + 1) + i); };
    for (int j = 0; j < q; ++j)
        for (int i = 0; i < q; ++i) {
            uint32_t a = id(i, j), b = id(i + 1, j), c = id(i, j + 1), e = id(i + 1, j + 1);
            idx.insert(idx.end(), {a, c, b, b, c, e});
        }
    // Skirts along the four borders, both windings (seen from either side of the seam).
    auto border = [&](auto at) {
        for (int k = 0; k < q; ++k) {
            glm::ivec2 p0 = at(k), p1 = at(k + 1);
            uint32_t t0 = id(p0.x, p0.y), t1 = id(p1.x, p1.y);
            uint32_t s0 = uint32_t(v.size()), s1 = s0 + 1;
            v.push_back({float(p0.x), float(p0.y), 1.f});
            v.push_back({float(p1.x), float(p1.y), 1.f});
            idx.insert(idx.end(), {t0, s0, t1, t1, s0, s1, t0, t1, s0, t1, s1, s0});
        }
    };
    border([&](int k) { return glm::ivec2(k, 0); });
    border([&](int k) { return glm::ivec2(k, q); });
    border([&](int k) { return glm::ivec2(0, k); });
    border([&](int k) { return glm::ivec2(q, k); });
    PatchMesh m;
    m.vao = gl::createVertexArray();
    m.vbo = gl::createBuffer();
    m.ibo = gl::createBuffer();
    glNamedBufferStorage(m.vbo.id(), GLsizeiptr(v.size() * sizeof(glm::vec3)), v.data(), 0);
    glNamedBufferStorage(m.ibo.id(), GLsizeiptr(idx.size() * sizeof(uint32_t)), idx.data(), 0);
    glVertexArrayVertexBuffer(m.vao.id(), 0, m.vbo.id(), 0, sizeof(glm::vec3));
    glVertexArrayElementBuffer(m.vao.id(), m.ibo.id());
    glEnableVertexArrayAttrib(m.vao.id(), 0);
    glVertexArrayAttribFormat(m.vao.id(), 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(m.vao.id(), 0, 0);
    m.indexCount = GLsizei(idx.size());
    return m;
}

struct TerrainChunk {
    glm::ivec2 firstPost;
    glm::vec3 lo, hi;  // world bounds (skirts included)
};

// Fills a dynamic storage buffer, growing it when needed.
void uploadDynamic(gl::Buffer& buf, size_t& capacity, const void* data, size_t bytes) {
    if (!buf || bytes > capacity) {
        capacity = std::max<size_t>(bytes, 256) * 3 / 2;
        buf = gl::createBuffer();
        glNamedBufferData(buf.id(), GLsizeiptr(capacity), nullptr, GL_DYNAMIC_DRAW);
    }
    if (bytes) glNamedBufferSubData(buf.id(), 0, GLsizeiptr(bytes), data);
}

}  // namespace

// [SECTION] Renderer state
struct Renderer::Impl {
    ShaderLibrary shaders;
    // Rock LODs in one vertex/index buffer; lodFirst/lodCount index into it.
    GpuMesh rock;
    std::vector<GLint> lodBaseVertex;
    std::vector<size_t> lodFirstIndex;
    std::vector<GLsizei> lodIndexCount;
    GpuMaterial rockMaps, terrainMaps;
    gl::Texture depositArrays[3];  // per preset: diffuse+specular, normal, packed (units 6, 7, 8)
    std::vector<DepositMapping> presetMapping;
    unsigned mappingsInUse = 0;    // rocks: bit 0, some instance maps by UV; bit 1, triplanar
    int terrainMapping = 0;
    bool shelterInUse = false;     // some instance's preset asks for shelter
    gl::Buffer frameUbo, instanceSsbo, visibleSsbo, chunkSsbo;
    size_t visibleCapacity = 0, chunkCapacity = 0;
    size_t instanceCount = 0;        // rock instances; the terrain block sits after them
    std::vector<glm::vec4> spheres;  // world bounding sphere per rock instance
    uint64_t instanceGeneration = 0; // bumped by every updateInstances()
    // Terrain
    bool hasTerrain = false;
    gl::Texture heights;
    PatchMesh patches[kTerrainLodCount];
    std::vector<TerrainChunk> chunks;
    int terrainRes = 0;
    float terrainSize = 0.f, terrainSpacing = 0.f, textureTiling = 1.f;
    glm::vec2 terrainHeightRange{0.f};
    // Shadow map
    gl::Texture shadowMap;
    gl::Framebuffer shadowFbo;
    int shadowSize = 0;
    // Shelter maps: one layer per distinct deposit direction (the instances' shelter index).
    std::vector<glm::vec3> shelterDirections;
    gl::Texture shelterMaps;
    gl::Framebuffer shelterFbo[kMaxShelterMaps];
    int shelterSize = 0;
    glm::mat4 shelterCached[kMaxShelterMaps];
    uint64_t shelterCachedGeneration[kMaxShelterMaps] = {};
    bool shelterValid[kMaxShelterMaps] = {};
    Target target;

    explicit Impl(std::string dir) : shaders(std::move(dir)) {}

    // Every preset's deposit maps as layers of three texture arrays (units 6, 7, 8).
    void uploadPresetMaps(const std::vector<PresetImages>& maps) {
        std::vector<const Image*> ds, nm, pk;
        for (const PresetImages& m : maps) {
            ds.push_back(&m.diffuseSpecular);
            nm.push_back(&m.normal);
            pk.push_back(&m.packed);
        }
        depositArrays[0] = uploadImages(GL_TEXTURE_2D_ARRAY, ds, true);
        depositArrays[1] = uploadImages(GL_TEXTURE_2D_ARRAY, nm, false);
        depositArrays[2] = uploadImages(GL_TEXTURE_2D_ARRAY, pk, false);
    }

    void bindMaterial(const GpuMaterial& m, bool merged) {
        if (merged) {
            glBindTextureUnit(0, m.packed[0].id());
            glBindTextureUnit(2, m.packed[1].id());
            glBindTextureUnit(5, m.packed[2].id());
        } else {
            for (GLuint i = 0; i < 6; ++i) glBindTextureUnit(i, m.maps[i].id());
        }
        for (GLuint i = 0; i < 3; ++i) glBindTextureUnit(6 + i, depositArrays[i].id());
    }

    Result<GLuint> program(const ShaderVariant& v) {
        const char* vs = v.terrain ? "terrain.vert" : "mesh.vert";
        Result<unsigned> p = shaders.program(vs, v.model == ShadingModel::BasicPhong ? "basic_phong.frag" : "deposit.frag", v.defines());
        if (!p) return p.takeError();
        return GLuint(*p);
    }
    Result<GLuint> depthProgram(bool terrain) {
        Result<unsigned> p = shaders.program(terrain ? "terrain.vert" : "mesh.vert", "depth_only.frag", {"DEPTH_ONLY"});
        if (!p) return p.takeError();
        return GLuint(*p);
    }

    void ensureShadowMap(int size) {
        if (size == shadowSize) return;
        shadowSize = size;
        shadowMap = makeDepthTexture(GL_TEXTURE_2D, size, 1);
        shadowFbo = gl::createFramebuffer();
        glNamedFramebufferTexture(shadowFbo.id(), GL_DEPTH_ATTACHMENT, shadowMap.id(), 0);
        glNamedFramebufferDrawBuffer(shadowFbo.id(), GL_NONE);
    }
    void ensureShelterMaps(int size) {
        if (size == shelterSize) return;
        shelterSize = size;
        shelterMaps = makeDepthTexture(GL_TEXTURE_2D_ARRAY, size, kMaxShelterMaps);
        for (int l = 0; l < kMaxShelterMaps; ++l) {
            shelterFbo[l] = gl::createFramebuffer();
            glNamedFramebufferTextureLayer(shelterFbo[l].id(), GL_DEPTH_ATTACHMENT, shelterMaps.id(), 0, l);
            glNamedFramebufferDrawBuffer(shelterFbo[l].id(), GL_NONE);
            shelterValid[l] = false;
        }
    }

    // Rock instances inside `frustum`, grouped by LOD (lodOf: sphere -> LOD, or -1 to skip).
    template <class LodOf>
    void selectInstances(const Frustum& frustum, bool cull, LodOf lodOf, std::vector<uint32_t>& out, size_t counts[3]) {
        const int lods = int(lodIndexCount.size());
        std::vector<uint32_t> byLod[3];
        for (size_t i = 0; i < instanceCount; ++i) {
            const glm::vec4& s = spheres[i];
            if (cull && !frustum.sphere(glm::vec3(s), s.w)) continue;
            int lod = cull ? std::clamp(lodOf(s), 0, lods - 1) : 0;
            byLod[lod].push_back(uint32_t(i));
        }
        out.clear();
        for (int l = 0; l < 3; ++l) {
            counts[l] = byLod[l].size();
            out.insert(out.end(), byLod[l].begin(), byLod[l].end());
        }
    }

    // Terrain chunks inside `frustum` by LOD; `out` gets (first post, stride) per chunk.
    template <class LodOf>
    void selectChunks(const Frustum& frustum, bool cull, LodOf lodOf, std::vector<glm::ivec4>& out, size_t counts[kTerrainLodCount]) {
        std::vector<glm::ivec4> byLod[kTerrainLodCount];
        for (const TerrainChunk& c : chunks) {
            if (cull && !frustum.box(c.lo, c.hi)) continue;
            int lod = cull ? std::clamp(lodOf(c), 0, kTerrainLodCount - 1) : 0;
            byLod[lod].push_back(glm::ivec4(c.firstPost, 1 << lod, 0));
        }
        out.clear();
        for (int l = 0; l < kTerrainLodCount; ++l) {
            counts[l] = byLod[l].size();
            out.insert(out.end(), byLod[l].begin(), byLod[l].end());
        }
    }
};

Renderer::Renderer() = default;
Renderer::~Renderer() = default;

size_t Renderer::instanceCount() const { return mImpl->instanceCount; }

Result<std::unique_ptr<Renderer>> Renderer::create(const std::string& shaderDir) {
    std::unique_ptr<Renderer> r(new Renderer());
    r->mImpl = std::make_unique<Impl>(shaderDir.empty() ? defaultShaderDirectory() : shaderDir);
    r->mImpl->frameUbo = gl::createBuffer();
    glNamedBufferData(r->mImpl->frameUbo.id(), sizeof(FrameGpu), nullptr, GL_DYNAMIC_DRAW);
    if (Status s = r->compileShaders(); !s) return s.takeError();
    return r;
}

std::vector<std::string> ShaderVariant::defines() const {
    std::vector<std::string> d;
    if (sunShadows) d.push_back("SUN_SHADOWS");
    if (model == ShadingModel::BasicPhong) return d;
    if (dropShadow) d.push_back("DROP_SHADOW");
    if (merged) d.push_back("MERGED");
    d.push_back("MAPPING " + std::to_string(mapping));
    if (shelter) d.push_back("SHELTER");
    return d;
}

std::string ShaderVariant::name() const {
    if (model == ShadingModel::BasicPhong) return std::string("BasicPhong") + (sunShadows ? ", sun shadows" : "");
    std::string n = merged ? "merged (4 textures)" : "8 textures";
    n += dropShadow ? ", drop shadow" : ", no drop shadow";
    n += mapping == 0 ? ", UV" : mapping == 1 ? ", triplanar" : ", UV/triplanar per instance";
    if (shelter) n += ", shelter";
    if (sunShadows) n += ", sun shadows";
    return n;
}

std::vector<ShaderVariant> allShaderVariants() {
    std::vector<ShaderVariant> out;
    for (bool terrain : {false, true})
        for (bool sun : {false, true}) {
            out.push_back({.model = ShadingModel::BasicPhong, .terrain = terrain, .sunShadows = sun});
            for (bool drop : {false, true})
                for (bool merged : {false, true})
                    for (int mapping : {0, 1, 2})
                        for (bool shelter : {false, true})
                            out.push_back({.model = ShadingModel::Deposit, .terrain = terrain, .dropShadow = drop, .merged = merged,
                                           .mapping = mapping, .shelter = shelter, .sunShadows = sun});
        }
    return out;
}

// The programs of a default frame (merged deposit shading, drop shadow, UV mapping, shelter, sun
// shadows) are built up front, so a broken shader fails here with its file and line; other
// variants are built on first use (each costs llvmpipe ~0.15 s to compile).
Status Renderer::compileShaders() {
    for (bool terrain : {false, true}) {
        if (Status s = compileVariant({.terrain = terrain, .shelter = true, .sunShadows = true}); !s) return s;
        if (Result<GLuint> p = mImpl->depthProgram(terrain); !p) return p.takeError();
    }
    return okStatus();
}

Status Renderer::compileVariant(const ShaderVariant& v) {
    if (Result<GLuint> p = mImpl->program(v); !p) return p.takeError();
    return okStatus();
}

Status Renderer::upload(const Scene& scene, const SceneAssets& a) {
    Impl& I = *mImpl;
    if (a.rockLods.empty() || a.rockLods[0].vertices.empty()) return makeError(scene.path + ": the rock mesh is empty");
    // All rock LODs in one buffer pair.
    TriMesh all;
    I.lodBaseVertex.clear();
    I.lodFirstIndex.clear();
    I.lodIndexCount.clear();
    for (const TriMesh& m : a.rockLods) {
        I.lodBaseVertex.push_back(GLint(all.vertices.size()));
        I.lodFirstIndex.push_back(all.indices.size());
        I.lodIndexCount.push_back(GLsizei(m.indices.size()));
        all.vertices.insert(all.vertices.end(), m.vertices.begin(), m.vertices.end());
        all.indices.insert(all.indices.end(), m.indices.begin(), m.indices.end());
    }
    I.rock = uploadMesh(all);
    I.rockMaps = uploadMaterial(a.rockMaps);
    I.hasTerrain = a.terrain.has_value();
    I.chunks.clear();
    if (I.hasTerrain) {
        const Heightfield& T = *a.terrain;
        I.terrainRes = T.resolution();
        I.terrainSize = T.size();
        I.terrainSpacing = T.spacing();
        I.textureTiling = scene.terrain.textureTiling;
        std::vector<float> h(size_t(I.terrainRes) * size_t(I.terrainRes));
        float lo = 1e30f, hi = -1e30f;
        for (int j = 0; j < I.terrainRes; ++j)
            for (int i = 0; i < I.terrainRes; ++i) {
                float v = T.post(i, j);
                h[size_t(j) * size_t(I.terrainRes) + size_t(i)] = v;
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        I.terrainHeightRange = {lo, hi};
        I.heights = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(I.heights.id(), 1, GL_R32F, I.terrainRes, I.terrainRes);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTextureSubImage2D(I.heights.id(), 0, 0, 0, I.terrainRes, I.terrainRes, GL_RED, GL_FLOAT, h.data());
        glTextureParameteri(I.heights.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(I.heights.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        for (int l = 0; l < kTerrainLodCount; ++l) I.patches[l] = makePatch(kTerrainChunkQuads >> l);
        const int n = std::max(1, (I.terrainRes - 2) / kTerrainChunkQuads + 1);
        const float skirt = 2.f * I.terrainSpacing * float(1 << (kTerrainLodCount - 1));
        for (int cj = 0; cj < n; ++cj)
            for (int ci = 0; ci < n; ++ci) {
                TerrainChunk c;
                c.firstPost = {ci * kTerrainChunkQuads, cj * kTerrainChunkQuads};
                int i1 = std::min(c.firstPost.x + kTerrainChunkQuads, I.terrainRes - 1);
                int j1 = std::min(c.firstPost.y + kTerrainChunkQuads, I.terrainRes - 1);
                float cl = 1e30f, ch = -1e30f;
                for (int j = c.firstPost.y; j <= j1; ++j)
                    for (int i = c.firstPost.x; i <= i1; ++i) {
                        cl = std::min(cl, T.post(i, j));
                        ch = std::max(ch, T.post(i, j));
                    }
                float x0 = -0.5f * I.terrainSize;
                c.lo = {x0 + float(c.firstPost.x) * I.terrainSpacing, cl - skirt, x0 + float(c.firstPost.y) * I.terrainSpacing};
                c.hi = {x0 + float(i1) * I.terrainSpacing, ch, x0 + float(j1) * I.terrainSpacing};
                I.chunks.push_back(c);
            }
        I.terrainMaps = uploadMaterial(a.terrainMaps);
    }
    if (a.presetMaps.empty()) return makeError(scene.path + ": no deposit presets loaded");
    I.uploadPresetMaps(a.presetMaps);
    updateInstances(scene, a);
    return okStatus();
}

void Renderer::updateInstances(const Scene& scene, const SceneAssets& a) {
    Impl& I = *mImpl;
    std::vector<RenderInstance> list;
    collectRenderInstances(scene, a, list);
    list.push_back(terrainRenderInstance(scene, a));  // the terrain's block sits after the rocks
    I.presetMapping.clear();
    for (const DepositPreset& p : a.presets.presets()) I.presetMapping.push_back(p.mapping);

    // Shelter maps: one per distinct direction (within about 1 degree), at most kMaxShelterMaps;
    // the directions after that use the closest map.
    I.shelterDirections.clear();
    auto shelterIndex = [&](const RenderInstance& r) {
        if (r.deposit.shelter <= 0.f) return -1;
        int best = -1;
        float bestDot = -2.f;
        for (size_t k = 0; k < I.shelterDirections.size(); ++k) {
            float d = glm::dot(I.shelterDirections[k], r.shelterDirection);
            if (d > bestDot) bestDot = d, best = int(k);
        }
        if (bestDot > 0.99985f) return best;
        if (int(I.shelterDirections.size()) < kMaxShelterMaps) {
            I.shelterDirections.push_back(r.shelterDirection);
            return int(I.shelterDirections.size()) - 1;
        }
        return best;
    };
    std::vector<InstanceGpu> data;
    data.reserve(list.size());
    I.spheres.clear();
    I.spheres.reserve(list.size());
    I.mappingsInUse = 0;
    I.shelterInUse = false;
    for (size_t i = 0; i < list.size(); ++i) {
        const RenderInstance& r = list[i];
        const size_t preset = size_t(std::clamp(r.preset, 0, int(a.presetMaps.size()) - 1));
        const DepositMapping mapping = I.presetMapping[preset];
        const int shelter = shelterIndex(r);
        if (i + 1 < list.size()) I.mappingsInUse |= mapping == DepositMapping::Triplanar ? 2u : 1u;
        else I.terrainMapping = int(mapping);
        I.shelterInUse |= shelter >= 0;
        data.push_back(packInstance(r.model, r.deposit, int(preset), mapping, a.presetMaps[preset].packedColor, shelter));
        if (i + 1 == list.size()) break;  // the terrain has no bounding sphere
        float s = std::max({glm::length(glm::vec3(r.model[0])), glm::length(glm::vec3(r.model[1])),
                            glm::length(glm::vec3(r.model[2]))});
        I.spheres.push_back(glm::vec4(glm::vec3(r.model[3]), a.rockRadius * s));
    }
    I.instanceCount = list.size() - 1;
    I.instanceSsbo = gl::createBuffer();
    glNamedBufferStorage(I.instanceSsbo.id(), GLsizeiptr(data.size() * sizeof(InstanceGpu)), data.data(), 0);
    ++I.instanceGeneration;
}

Result<Image> Renderer::render(const Scene& scene, const Camera& cam, const RenderOptions& o) {
    Impl& I = *mImpl;
    const int w = o.width > 0 ? o.width : scene.render.width;
    const int h = o.height > 0 ? o.height : scene.render.height;
    int samples = o.samples > 0 ? o.samples : scene.render.samples;
    GLint maxSamples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    samples = std::clamp(samples, 1, int(maxSamples));
    I.target.ensure(w, h, samples);

    const glm::vec3 sunDir = glm::normalize(scene.sun.direction);
    const bool shadows = o.shadows && sunDir.y > 0.f;
    const bool shelter = o.shelter && I.shelterInUse && !I.shelterDirections.empty() && o.shading == ShadingModel::Deposit;
    ShaderVariant rockVariant{.model = o.shading, .dropShadow = o.dropShadow, .merged = o.merged, .shelter = shelter, .sunShadows = shadows};
    rockVariant.mapping = o.mapping >= 0 ? std::min(o.mapping, 2) : I.mappingsInUse == 2u ? 1 : I.mappingsInUse == 3u ? 2 : 0;
    ShaderVariant terrainVariant = rockVariant;
    terrainVariant.terrain = true;
    terrainVariant.mapping = o.mapping >= 0 ? std::min(o.mapping, 2) : I.terrainMapping;
    Result<GLuint> prog = I.program(rockVariant);
    if (!prog) return prog.takeError();
    Result<GLuint> terrainProg = I.program(terrainVariant);
    if (!terrainProg) return terrainProg.takeError();

    FrameGpu f{};
    f.view = glm::lookAt(cam.position, cam.target, glm::vec3(0, 1, 0));
    if (std::fabs(glm::normalize(cam.target - cam.position).y) > 0.999f)
        f.view = glm::lookAt(cam.position, cam.target, glm::vec3(0, 0, -1));  // looking straight down/up
    const float aspect = float(w) / float(h);
    f.proj = glm::perspective(glm::radians(cam.fov), aspect, cam.nearPlane, cam.farPlane);
    f.viewProj = f.proj * f.view;
    f.cameraPos = glm::vec4(cam.position, 1.f);
    f.sunDirection = glm::vec4(sunDir, 0.f);
    f.sunColor = glm::vec4(scene.sun.color * scene.sun.intensity, 0.f);
    f.skyColor = glm::vec4(scene.sky.color * scene.sky.intensity, 0.f);
    f.groundColor = glm::vec4(scene.sky.groundColor * scene.sky.intensity, 0.f);
    f.options = glm::ivec4(int(o.view), shadows ? 1 : 0, 0, 0);

    // Directional depth maps (the sun's shadow map, the shelter maps) cover a sphere around the
    // view frustum up to a distance, or the whole terrain when that is smaller; the centre is
    // snapped to whole texels so the map does not shimmer when the camera moves.
    auto fitDirectional = [&](const glm::vec3& dir, float distance, int size, float* texelOut) {
        float dist = distance > 0.f ? distance : std::min(cam.farPlane, 400.f);
        glm::mat4 invView = glm::inverse(f.view);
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
        if (I.hasTerrain) {  // no need to cover more than the terrain
            float tr = 0.5f * I.terrainSize * 1.4143f + 0.5f * (I.terrainHeightRange.y - I.terrainHeightRange.x);
            if (tr < radius) {
                radius = tr;
                centre = glm::vec3(0.f, 0.5f * (I.terrainHeightRange.x + I.terrainHeightRange.y), 0.f);
            }
        }
        glm::vec3 up = std::fabs(dir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        glm::mat4 lightView = glm::lookAt(glm::vec3(0.f), -dir, up);
        glm::vec3 lc = glm::vec3(lightView * glm::vec4(centre, 1.f));
        float texel = 2.f * radius / float(size);
        lc.x = std::floor(lc.x / texel) * texel;
        lc.y = std::floor(lc.y / texel) * texel;
        // Casters between the sphere and the source (a hill outside the view) still cast.
        float extra = I.hasTerrain ? (I.terrainHeightRange.y - I.terrainHeightRange.x) / std::max(std::fabs(dir.y), 0.1f) : radius;
        glm::mat4 proj = glm::ortho(lc.x - radius, lc.x + radius, lc.y - radius, lc.y + radius, -lc.z - radius - extra, -lc.z + radius);
        *texelOut = texel;
        return proj * lightView;
    };
    if (shadows) {
        I.ensureShadowMap(std::clamp(o.shadowMapSize, 256, 8192));
        float texel = 0.f;
        f.shadowViewProj = fitDirectional(sunDir, o.shadowDistance, I.shadowSize, &texel);
        f.shadowParams = glm::vec4(1.f / float(I.shadowSize), 1.5f * texel, 0.0005f, 0.75f);
    }
    if (shelter) {
        I.ensureShelterMaps(std::clamp(o.shelterMapSize, 64, 8192));
        for (size_t k = 0; k < I.shelterDirections.size(); ++k) {
            float texel = 0.f;
            f.shelterViewProj[k] = fitDirectional(I.shelterDirections[k], o.shelterDistance, I.shelterSize, &texel);
            f.shelterParams[k] = glm::vec4(1.f / float(I.shelterSize), 1.f * texel, 0.0002f, 0.f);
        }
    }
    glNamedBufferSubData(I.frameUbo.id(), 0, sizeof f, &f);

    // Visibility: main view and (when on) the sun's view, each grouped by LOD.
    const float pixelsPerRadian = 0.5f * float(h) / std::tan(glm::radians(cam.fov) * 0.5f);
    auto rockLod = [&](const glm::vec4& s) {
        float d = std::max(glm::length(glm::vec3(s) - cam.position), 1e-3f);
        float px = s.w / d * pixelsPerRadian * o.lodScale;  // projected radius in pixels
        return px > 60.f ? 0 : px > 20.f ? 1 : 2;
    };
    auto chunkLod = [&](const TerrainChunk& c) {
        glm::vec3 q = glm::clamp(cam.position, c.lo, c.hi);
        float d = glm::length(q - cam.position);
        float worldChunk = float(kTerrainChunkQuads) * I.terrainSpacing;
        // Post spacing on screen stays near a few pixels: one LOD step per doubling of distance.
        float px = worldChunk / std::max(d, 1e-3f) * pixelsPerRadian * o.lodScale;
        int lod = 0;
        while (lod + 1 < kTerrainLodCount && px < 320.f / float(1 << lod)) ++lod;
        return lod;
    };
    std::vector<uint32_t> visible;
    size_t lodCounts[3];
    I.selectInstances(Frustum(f.viewProj), o.cull, rockLod, visible, lodCounts);
    std::vector<glm::ivec4> chunkList;
    size_t chunkCounts[kTerrainLodCount] = {0, 0, 0, 0};
    if (I.hasTerrain) I.selectChunks(Frustum(f.viewProj), o.cull, chunkLod, chunkList, chunkCounts);

    // Depth passes: the sun's shadow map, then the shelter maps that changed. Each appends its
    // casters to the visible and chunk lists.
    struct DepthPass {
        glm::mat4 viewProj;
        GLuint fbo;
        int size;
        size_t rockCounts[3] = {0, 0, 0}, rockBase = 0;
        size_t chunkCounts[kTerrainLodCount] = {0, 0, 0, 0}, chunkBase = 0;
        bool shadow = false;
    };
    std::vector<DepthPass> passes;
    std::vector<uint32_t> allVisible = visible, casters;
    std::vector<glm::ivec4> allChunks = chunkList, casterChunks;
    auto addPass = [&](DepthPass pass, auto rockLodOf, auto chunkLodOf, bool terrainCasts) {
        Frustum lf(pass.viewProj);
        I.selectInstances(lf, true, rockLodOf, casters, pass.rockCounts);
        pass.rockBase = allVisible.size();
        allVisible.insert(allVisible.end(), casters.begin(), casters.end());
        if (I.hasTerrain && terrainCasts) {
            I.selectChunks(lf, true, chunkLodOf, casterChunks, pass.chunkCounts);
            pass.chunkBase = allChunks.size();
            allChunks.insert(allChunks.end(), casterChunks.begin(), casterChunks.end());
        }
        passes.push_back(pass);
    };
    if (shadows)  // casters: what the sun sees, one LOD coarser than the view would pick
        addPass({.viewProj = f.shadowViewProj, .fbo = I.shadowFbo.id(), .size = I.shadowSize, .shadow = true},
                [&](const glm::vec4& s) { return rockLod(s) + 1; }, [&](const TerrainChunk& c) { return chunkLod(c) + 1; }, true);
    int shelterRefreshed = 0;
    if (shelter)
        for (size_t k = 0; k < I.shelterDirections.size(); ++k) {
            // Cached until the map's placement or the instances change. The casters' LOD does
            // not follow the camera, so a cached map stays right when only the camera moves.
            // Only rocks cast: a heightfield has no overhangs, and its view-dependent LOD would
            // shelter its own crests where a coarse patch lies below the map's.
            if (I.shelterValid[k] && I.shelterCachedGeneration[k] == I.instanceGeneration && I.shelterCached[k] == f.shelterViewProj[k])
                continue;
            I.shelterValid[k] = true;
            I.shelterCached[k] = f.shelterViewProj[k];
            I.shelterCachedGeneration[k] = I.instanceGeneration;
            ++shelterRefreshed;
            // LOD by the caster's size in the map (as the view does by pixels): a stone a few
            // texels wide needs no more than the cage's limit surface.
            const float texel = f.shelterParams[k].y;  // the normal offset is one texel (m)
            auto lodInMap = [texel](const glm::vec4& sph) {
                float px = sph.w / std::max(texel, 1e-6f);
                return px > 60.f ? 0 : px > 20.f ? 1 : 2;
            };
            addPass({.viewProj = f.shelterViewProj[k], .fbo = I.shelterFbo[k].id(), .size = I.shelterSize},
                    lodInMap, [](const TerrainChunk&) { return 0; }, false);
        }
    uploadDynamic(I.visibleSsbo, I.visibleCapacity, allVisible.data(), allVisible.size() * sizeof(uint32_t));
    uploadDynamic(I.chunkSsbo, I.chunkCapacity, allChunks.data(), allChunks.size() * sizeof(glm::ivec4));

    mStats = {};
    mStats.variant = rockVariant.name();
    mStats.shelterMaps = shelter ? int(I.shelterDirections.size()) : 0;
    mStats.shelterRefreshed = shelterRefreshed;
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, I.frameUbo.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, I.instanceSsbo.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, I.visibleSsbo.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, I.chunkSsbo.id());
    if (I.hasTerrain) glBindTextureUnit(10, I.heights.id());

    auto drawTerrain = [&](GLuint p, const size_t counts[], size_t base) {
        glUseProgram(p);
        glUniform1i(glGetUniformLocation(p, "uTerrainInstance"), GLint(I.instanceCount));
        glUniform1i(glGetUniformLocation(p, "uResolution"), I.terrainRes);
        float skirt = 2.f * I.terrainSpacing;
        glUniform4f(glGetUniformLocation(p, "uTerrain"), -0.5f * I.terrainSize, I.terrainSpacing, skirt, I.textureTiling);
        GLint baseLoc = glGetUniformLocation(p, "uChunkBase");
        size_t first = base;
        int draws = 0;
        for (int l = 0; l < kTerrainLodCount; ++l) {
            if (counts[l] == 0) continue;
            glUniform1i(baseLoc, GLint(first));
            glBindVertexArray(I.patches[l].vao.id());
            glDrawElementsInstanced(GL_TRIANGLES, I.patches[l].indexCount, GL_UNSIGNED_INT, nullptr, GLsizei(counts[l]));
            first += counts[l];
            ++draws;
        }
        return draws;
    };
    auto drawRocks = [&](GLuint p, const size_t counts[], size_t base, size_t* triangles) {
        glUseProgram(p);
        GLint baseLoc = glGetUniformLocation(p, "uVisibleBase");
        glBindVertexArray(I.rock.vao.id());
        size_t first = base;
        int draws = 0;
        for (size_t l = 0; l < I.lodIndexCount.size(); ++l) {
            if (counts[l] == 0) continue;
            glUniform1i(baseLoc, GLint(first));
            glDrawElementsInstancedBaseVertex(GL_TRIANGLES, I.lodIndexCount[l], GL_UNSIGNED_INT,
                                              reinterpret_cast<const void*>(I.lodFirstIndex[l] * sizeof(uint32_t)),
                                              GLsizei(counts[l]), I.lodBaseVertex[l]);
            if (triangles) *triangles += size_t(I.lodIndexCount[l] / 3) * counts[l];
            first += counts[l];
            ++draws;
        }
        return draws;
    };

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glFrontFace(GL_CCW);
    glDisable(GL_FRAMEBUFFER_SRGB);  // linear RGBA16F target: sRGB happens on output

    if (!passes.empty()) {
        Result<GLuint> dRock = I.depthProgram(false), dTerrain = I.depthProgram(true);
        if (!dRock) return dRock.takeError();
        if (!dTerrain) return dTerrain.takeError();
        glDisable(GL_CULL_FACE);  // rocks are closed; both faces keep thin parts casting
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.5f, 2.f);
        for (const DepthPass& pass : passes) {
            glBindFramebuffer(GL_FRAMEBUFFER, pass.fbo);
            glViewport(0, 0, pass.size, pass.size);
            float one = 1.f;
            glClearNamedFramebufferfv(pass.fbo, GL_DEPTH, 0, &one);
            for (GLuint p : {*dRock, *dTerrain}) {
                glUseProgram(p);
                glUniformMatrix4fv(glGetUniformLocation(p, "uDepthViewProj"), 1, GL_FALSE, glm::value_ptr(pass.viewProj));
            }
            int d = 0;
            if (I.hasTerrain) d += drawTerrain(*dTerrain, pass.chunkCounts, pass.chunkBase);
            d += drawRocks(*dRock, pass.rockCounts, pass.rockBase, nullptr);
            if (pass.shadow) mStats.shadowDrawCalls = d;
            mStats.drawCalls += d;
        }
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    if (!I.shelterMaps) I.ensureShelterMaps(64);  // a valid binding when off
    glBindTextureUnit(12, I.shelterMaps.id());
    glBindTextureUnit(11, I.shadowMap ? I.shadowMap.id() : 0);
    if (!I.shadowMap) I.ensureShadowMap(256), glBindTextureUnit(11, I.shadowMap.id());  // a valid binding when off

    glBindFramebuffer(GL_FRAMEBUFFER, I.target.drawFbo());
    glViewport(0, 0, w, h);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glm::vec4 clear = o.view == DebugView::Shaded ? glm::vec4(scene.sky.background, 1.f) : glm::vec4(0.f, 0.f, 0.f, 0.f);
    glClearNamedFramebufferfv(I.target.drawFbo(), GL_COLOR, 0, glm::value_ptr(clear));
    float one = 1.f;
    glClearNamedFramebufferfv(I.target.drawFbo(), GL_DEPTH, 0, &one);

    if (I.hasTerrain) {
        I.bindMaterial(I.terrainMaps, o.merged);
        mStats.drawCalls += drawTerrain(*terrainProg, chunkCounts, 0);
        for (int l = 0; l < kTerrainLodCount; ++l) {
            mStats.terrainChunks += chunkCounts[l];
            mStats.triangles += chunkCounts[l] * size_t(I.patches[l].indexCount / 3);
        }
    }
    if (!visible.empty()) {
        I.bindMaterial(I.rockMaps, o.merged);
        mStats.drawCalls += drawRocks(*prog, lodCounts, 0, &mStats.triangles);
    }
    mStats.instances = visible.size();
    mStats.culled = I.instanceCount - visible.size();
    for (int l = 0; l < 3; ++l) mStats.lodInstances[l] = lodCounts[l];
    glBindVertexArray(0);
    I.target.resolve();

    Image img(w, h, 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, I.target.resolveFbo.id());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    std::vector<float> raw(size_t(w) * size_t(h) * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, raw.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (GLenum err = glGetError(); err != GL_NO_ERROR)
        return makeError("GL: error 0x" + [&] { char b[16]; std::snprintf(b, sizeof b, "%04X", err); return std::string(b); }() + " while rendering");
    // GL rows are bottom-up; images are top-down.
    const size_t row = size_t(w) * 4;
    for (int y = 0; y < h; ++y) std::memcpy(&img.pixels[size_t(y) * row], &raw[size_t(h - 1 - y) * row], row * sizeof(float));
    return img;
}

float tonemap(Tonemap op, float v) {
    if (op == Tonemap::None) return v;
    // ACES filmic curve, Narkowicz's fit (2015): keeps highlights (sunlit snow) from clipping.
    v = std::max(v, 0.f) * 0.6f;
    return std::clamp((v * (2.51f * v + 0.03f)) / (v * (2.43f * v + 0.59f) + 0.14f), 0.f, 1.f);
}

int decodeInstanceId(const float* p) {
    if (p[3] < 0.5f) return -1;
    const int k = int(std::lround(p[0] * 255.f)) + 256 * int(std::lround(p[1] * 255.f)) + 65536 * int(std::lround(p[2] * 255.f));
    return k - 1;
}

Status saveRender(const std::string& path, const Image& linear, float exposure, Tonemap op) {
    const std::string ext = lowerExtension(path);
    const bool png = ext == ".png";
    // RGB out: every pixel is opaque (sky or geometry), so alpha would carry nothing.
    Image out(linear.width, linear.height, 3);
    for (int y = 0; y < linear.height; ++y)
        for (int x = 0; x < linear.width; ++x)
            for (int c = 0; c < 3; ++c) {
                float v = linear.at(x, y)[c] * exposure;
                out.at(x, y)[c] = png ? linearToSrgb(tonemap(op, v)) : v;
            }
    return saveImage(path, out);
}

// [SECTION] Fill-rate benchmark
Result<std::vector<FillResult>> runFillBenchmark(const SceneAssets& a, const FillBenchDesc& d) {
    auto rendererOr = Renderer::create(d.shaderDir);
    if (!rendererOr) return rendererOr.takeError();
    Renderer& r = **rendererOr;
    Renderer::Impl& I = r.impl();

    // A full-screen quad, tilted normal so the deposit mask varies across it, UVs tiling 4x.
    TriMesh quad;
    glm::vec3 n = glm::normalize(glm::vec3(0.f, 0.7f, 0.7f));
    glm::vec4 t(1.f, 0.f, 0.f, 1.f);
    quad.vertices = {{{-1, -1, 0.5f}, n, t, {0, 0}}, {{1, -1, 0.5f}, n, t, {4, 0}},
                     {{1, 1, 0.5f}, n, t, {4, 4}},   {{-1, 1, 0.5f}, n, t, {0, 4}}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    GpuMesh mesh = uploadMesh(quad);
    GpuMaterial mat = uploadMaterial(a.rockMaps);
    if (a.presetMaps.empty()) return makeError("the fill benchmark needs the deposit presets");
    I.uploadPresetMaps(a.presetMaps);
    // The snow preset's parameters (the article's look), on layer 0 of the shelter maps.
    const int snow = std::max(0, a.presets.indexOf("snow"));
    const DepositParams p = a.presets.size() ? a.presets.presets()[size_t(snow)].params : DepositParams{};
    auto instanceFor = [&](DepositMapping mapping) {
        return packInstance(glm::mat4(1.f), p, snow, mapping, a.presetMaps[size_t(snow)].packedColor, 0);
    };
    InstanceGpu insts[2] = {instanceFor(DepositMapping::Uv), instanceFor(DepositMapping::Triplanar)};
    I.instanceSsbo = gl::createBuffer();
    glNamedBufferStorage(I.instanceSsbo.id(), sizeof insts, insts, 0);
    const uint32_t visibleIds[2] = {0, 1};
    uploadDynamic(I.visibleSsbo, I.visibleCapacity, visibleIds, sizeof visibleIds);
    I.ensureShadowMap(256);
    glBindTextureUnit(11, I.shadowMap.id());
    I.ensureShelterMaps(1024);
    for (int l = 0; l < kMaxShelterMaps; ++l) {
        float one = 1.f;
        glClearNamedFramebufferfv(I.shelterFbo[l].id(), GL_DEPTH, 0, &one);
    }
    glBindTextureUnit(12, I.shelterMaps.id());
    FrameGpu f{};
    f.view = f.proj = f.viewProj = glm::mat4(1.f);
    f.cameraPos = {0, 0, 5, 1};
    f.sunDirection = glm::vec4(glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f)), 0);
    f.sunColor = {2, 2, 2, 0};
    f.skyColor = {0.3f, 0.35f, 0.4f, 0};
    f.groundColor = {0.1f, 0.1f, 0.1f, 0};
    for (int l = 0; l < kMaxShelterMaps; ++l) {
        f.shelterViewProj[l] = glm::mat4(1.f);  // the quad lies inside the map: every lookup is taken
        f.shelterParams[l] = glm::vec4(1.f / 1024.f, 0.01f, 0.0005f, 0.f);
    }
    glNamedBufferSubData(I.frameUbo.id(), 0, sizeof f, &f);

    // Single-sample target with depth attached (DESIGN.md §8: without depth llvmpipe skips draws
    // that a later full-tile draw covers) and depth test ALWAYS so every draw shades every pixel.
    I.target.ensure(d.width, d.height, 1);
    glBindFramebuffer(GL_FRAMEBUFFER, I.target.drawFbo());
    glViewport(0, 0, d.width, d.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDisable(GL_CULL_FACE);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, I.frameUbo.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, I.instanceSsbo.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, I.visibleSsbo.id());
    glBindVertexArray(mesh.vao.id());

    struct Variant { ShaderVariant v; int textures, fetches; };
    const ShadingModel D = ShadingModel::Deposit;
    const Variant variants[] = {
        {{.model = ShadingModel::BasicPhong}, 3, 3},
        {{.model = D, .dropShadow = true, .merged = false}, 8, 8},
        {{.model = D, .dropShadow = false, .merged = false}, 8, 8},
        {{.model = D, .dropShadow = true, .merged = true}, 4, 4},
        {{.model = D, .dropShadow = false, .merged = true}, 4, 4},
        {{.model = D, .dropShadow = true, .merged = true, .mapping = 1}, 4, 6},
        {{.model = D, .dropShadow = true, .merged = true, .shelter = true}, 5, 8},
        {{.model = D, .dropShadow = true, .merged = false, .mapping = 1}, 8, 12},
    };
    std::vector<std::vector<double>> samples(std::size(variants));
    auto drawBatch = [&](const Variant& v, GLuint prog, int draws) {
        I.bindMaterial(mat, v.v.merged);
        glUseProgram(prog);
        // The triplanar rows read instance 1 (its mapping flag set), the others instance 0.
        glUniform1i(glGetUniformLocation(prog, "uVisibleBase"), v.v.mapping == 1 ? 1 : 0);
        for (int k = 0; k < draws; ++k) {
            glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, nullptr);
            glFlush();
        }
        glFinish();
    };
    // Warm-up: compile, JIT and page in every variant once.
    std::vector<GLuint> progs;
    for (const Variant& v : variants) {
        Result<GLuint> prog = I.program(v.v);
        if (!prog) return prog.takeError();
        progs.push_back(*prog);
        drawBatch(v, *prog, 1);
    }
    for (int round = 0; round < d.rounds; ++round)
        for (size_t vi = 0; vi < std::size(variants); ++vi) {
            auto t0 = std::chrono::steady_clock::now();
            drawBatch(variants[vi], progs[vi], d.drawsPerRound);
            double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            samples[vi].push_back(double(d.width) * d.height * d.drawsPerRound / s / 1e6);
        }
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDepthFunc(GL_LESS);
    std::vector<FillResult> out;
    for (size_t vi = 0; vi < std::size(variants); ++vi) {
        std::vector<double> v = samples[vi];
        std::sort(v.begin(), v.end());
        double median = v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
        const ShaderVariant& sv = variants[vi].v;
        std::string name = sv.model == ShadingModel::BasicPhong ? "BasicPhong" : "Deposit, " + sv.name();
        out.push_back({name, variants[vi].textures, variants[vi].fetches, median});
    }
    return out;
}

}  // namespace scree
