#include "render/Renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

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
};
static_assert(sizeof(FrameGpu) == 3 * 64 + 6 * 16);

struct InstanceGpu {
    glm::mat4 model, normalMatrix;
    glm::vec4 coverage, direction, shadowColor, rimLight, rimLightDeposit, gloss, tiling;
};
static_assert(sizeof(InstanceGpu) == 2 * 64 + 7 * 16);

InstanceGpu packInstance(const glm::mat4& model, const DepositParams& p) {
    InstanceGpu g;
    g.model = model;
    g.normalMatrix = glm::mat4(glm::inverseTranspose(glm::mat3(model)));
    g.coverage = {p.coverage, p.transition, p.thickness, p.shadowWidth};
    glm::vec3 d = glm::length(p.direction) > 1e-6f ? glm::normalize(p.direction) : glm::vec3(0, 1, 0);
    g.direction = {d, float(p.profile)};
    g.shadowColor = {p.shadowColor, p.rimPower};
    g.rimLight = {p.rimLight, p.specularStrength};
    g.rimLightDeposit = {p.rimLightDeposit, p.specularDepositStrength};
    g.gloss = {p.glossiness, p.glossinessDeposit, p.depositTiling, p.normalDepositStrength};
    g.tiling = {p.detailTiling, 0.f, 0.f, 0.f};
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

gl::Texture uploadTexture(const Image& img, bool srgb) {
    GLenum internal, format;
    switch (img.channels) {
        case 1: internal = GL_R8; format = GL_RED; break;
        case 2: internal = GL_RG8; format = GL_RG; break;
        case 3: internal = srgb ? GL_SRGB8 : GL_RGB8; format = GL_RGB; break;
        default: internal = srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8; format = GL_RGBA; break;
    }
    std::vector<uint8_t> bytes(img.pixels.size());
    for (size_t i = 0; i < bytes.size(); ++i)
        bytes[i] = uint8_t(std::lround(std::clamp(img.pixels[i], 0.f, 1.f) * 255.f));
    int levels = 1;
    for (int s = std::max(img.width, img.height); s > 1; s >>= 1) ++levels;
    gl::Texture t = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(t.id(), levels, internal, img.width, img.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(t.id(), 0, 0, 0, img.width, img.height, format, GL_UNSIGNED_BYTE, bytes.data());
    glGenerateTextureMipmap(t.id());
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    // Anisotropic filtering is left off: llvmpipe's implementation costs tens of fetches per
    // sample (a 64x64 frame took minutes), and goldens must not depend on a GPU's own choice.
    return t;
}

struct GpuMaterial {
    gl::Texture maps[6];  // diffuse, specular, normal, cavity, detail diffuse, detail normal
};

GpuMaterial uploadMaterial(const MaterialImages& m) {
    GpuMaterial g;
    g.maps[0] = uploadTexture(m.diffuse, true);
    g.maps[1] = uploadTexture(m.specular, false);
    g.maps[2] = uploadTexture(m.normal, false);
    g.maps[3] = uploadTexture(m.cavity, false);
    g.maps[4] = uploadTexture(m.detailDiffuse, false);
    g.maps[5] = uploadTexture(m.detailNormal, false);
    return g;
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

// [SECTION] Renderer state
struct Renderer::Impl {
    ShaderLibrary shaders;
    GpuMesh rock, terrain;
    bool hasTerrain = false;
    GpuMaterial rockMaps, terrainMaps;
    gl::Texture deposit[3];  // diffuse, normal, specular
    gl::Buffer frameUbo, instanceSsbo;
    size_t instanceCount = 0;  // rock instances; the terrain block sits after them
    Target target;

    explicit Impl(std::string dir) : shaders(std::move(dir)) {}

    void bindMaterial(const GpuMaterial& m) {
        for (GLuint i = 0; i < 6; ++i) glBindTextureUnit(i, m.maps[i].id());
        for (GLuint i = 0; i < 3; ++i) glBindTextureUnit(6 + i, deposit[i].id());
    }

    Result<GLuint> program(ShadingModel model, bool dropShadow) {
        std::vector<std::string> defs;
        if (dropShadow) defs.push_back("DROP_SHADOW");
        Result<unsigned> p = model == ShadingModel::BasicPhong ? shaders.program("mesh.vert", "basic_phong.frag", defs)
                                                               : shaders.program("mesh.vert", "deposit.frag", defs);
        if (!p) return p.takeError();
        return GLuint(*p);
    }
};

Renderer::Renderer() = default;
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(const std::string& shaderDir) {
    std::unique_ptr<Renderer> r(new Renderer());
    r->mImpl = std::make_unique<Impl>(shaderDir.empty() ? defaultShaderDirectory() : shaderDir);
    r->mImpl->frameUbo = gl::createBuffer();
    glNamedBufferData(r->mImpl->frameUbo.id(), sizeof(FrameGpu), nullptr, GL_DYNAMIC_DRAW);
    if (Status s = r->compileShaders(); !s) return s.takeError();
    return r;
}

Status Renderer::compileShaders() {
    for (ShadingModel m : {ShadingModel::Deposit, ShadingModel::BasicPhong})
        for (bool shadow : {true, false})
            if (Result<GLuint> p = mImpl->program(m, shadow); !p) return p.takeError();
    return okStatus();
}

Status Renderer::upload(const Scene& scene, const SceneAssets& a) {
    Impl& I = *mImpl;
    if (a.rock.vertices.empty()) return makeError(scene.path + ": the rock mesh is empty");
    I.rock = uploadMesh(a.rock);
    I.rockMaps = uploadMaterial(a.rockMaps);
    I.hasTerrain = a.terrain.has_value();
    if (I.hasTerrain) {
        I.terrain = uploadMesh(a.terrainMesh);
        I.terrainMaps = uploadMaterial(a.terrainMaps);
    }
    I.deposit[0] = uploadTexture(a.depositDiffuse, true);
    I.deposit[1] = uploadTexture(a.depositNormal, false);
    I.deposit[2] = uploadTexture(a.depositSpecular, false);
    updateInstances(scene, a);
    return okStatus();
}

void Renderer::updateInstances(const Scene& scene, const SceneAssets& a) {
    Impl& I = *mImpl;
    std::vector<InstanceGpu> data;
    data.reserve(scene.instances.size() + 1);
    for (size_t i = 0; i < scene.instances.size(); ++i)
        data.push_back(packInstance(a.instanceMatrices[i], scene.instanceDeposit(scene.instances[i])));
    data.push_back(packInstance(glm::mat4(1.f), scene.terrainDepositParams()));
    I.instanceCount = scene.instances.size();
    I.instanceSsbo = gl::createBuffer();
    glNamedBufferStorage(I.instanceSsbo.id(), GLsizeiptr(data.size() * sizeof(InstanceGpu)), data.data(), 0);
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

    Result<GLuint> prog = I.program(o.shading, o.dropShadow);
    if (!prog) return prog.takeError();

    FrameGpu f{};
    f.view = glm::lookAt(cam.position, cam.target, glm::vec3(0, 1, 0));
    if (std::fabs(glm::normalize(cam.target - cam.position).y) > 0.999f)
        f.view = glm::lookAt(cam.position, cam.target, glm::vec3(0, 0, -1));  // looking straight down/up
    f.proj = glm::perspective(glm::radians(cam.fov), float(w) / float(h), cam.nearPlane, cam.farPlane);
    f.viewProj = f.proj * f.view;
    f.cameraPos = glm::vec4(cam.position, 1.f);
    f.sunDirection = glm::vec4(glm::normalize(scene.sun.direction), 0.f);
    f.sunColor = glm::vec4(scene.sun.color * scene.sun.intensity, 0.f);
    f.skyColor = glm::vec4(scene.sky.color * scene.sky.intensity, 0.f);
    f.groundColor = glm::vec4(scene.sky.groundColor * scene.sky.intensity, 0.f);
    f.options = glm::ivec4(int(o.view), 0, 0, 0);
    glNamedBufferSubData(I.frameUbo.id(), 0, sizeof f, &f);

    glBindFramebuffer(GL_FRAMEBUFFER, I.target.drawFbo());
    glViewport(0, 0, w, h);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_FRAMEBUFFER_SRGB);  // linear RGBA16F target: sRGB happens on output
    glm::vec4 clear = o.view == DebugView::Shaded ? glm::vec4(scene.sky.background, 1.f) : glm::vec4(0.f, 0.f, 0.f, 0.f);
    glClearNamedFramebufferfv(I.target.drawFbo(), GL_COLOR, 0, glm::value_ptr(clear));
    float one = 1.f;
    glClearNamedFramebufferfv(I.target.drawFbo(), GL_DEPTH, 0, &one);

    glUseProgram(*prog);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, I.frameUbo.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, I.instanceSsbo.id());
    GLint baseLoc = glGetUniformLocation(*prog, "uInstanceBase");
    mStats = {};
    if (I.hasTerrain) {
        I.bindMaterial(I.terrainMaps);
        glUniform1i(baseLoc, GLint(I.instanceCount));
        glBindVertexArray(I.terrain.vao.id());
        glDrawElements(GL_TRIANGLES, I.terrain.indexCount, GL_UNSIGNED_INT, nullptr);
        mStats.drawCalls++;
        mStats.triangles += size_t(I.terrain.indexCount / 3);
    }
    if (I.instanceCount > 0) {
        I.bindMaterial(I.rockMaps);
        glUniform1i(baseLoc, 0);
        glBindVertexArray(I.rock.vao.id());
        glDrawElementsInstanced(GL_TRIANGLES, I.rock.indexCount, GL_UNSIGNED_INT, nullptr, GLsizei(I.instanceCount));
        mStats.drawCalls++;
        mStats.instances = I.instanceCount;
        mStats.triangles += size_t(I.rock.indexCount / 3) * I.instanceCount;
    }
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

Status saveRender(const std::string& path, const Image& linear, float exposure, Tonemap op) {
    std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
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
    I.deposit[0] = uploadTexture(a.depositDiffuse, true);
    I.deposit[1] = uploadTexture(a.depositNormal, false);
    I.deposit[2] = uploadTexture(a.depositSpecular, false);
    DepositParams p;
    InstanceGpu inst = packInstance(glm::mat4(1.f), p);
    I.instanceSsbo = gl::createBuffer();
    glNamedBufferStorage(I.instanceSsbo.id(), sizeof inst, &inst, 0);
    FrameGpu f{};
    f.view = f.proj = f.viewProj = glm::mat4(1.f);
    f.cameraPos = {0, 0, 5, 1};
    f.sunDirection = glm::vec4(glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f)), 0);
    f.sunColor = {2, 2, 2, 0};
    f.skyColor = {0.3f, 0.35f, 0.4f, 0};
    f.groundColor = {0.1f, 0.1f, 0.1f, 0};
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
    I.bindMaterial(mat);
    glBindVertexArray(mesh.vao.id());

    struct Variant { const char* name; ShadingModel model; bool shadow; int textures; };
    const Variant variants[] = {{"BasicPhong", ShadingModel::BasicPhong, false, 3},
                                {"Deposit", ShadingModel::Deposit, true, 9},
                                {"Deposit, no drop shadow", ShadingModel::Deposit, false, 9}};
    std::vector<std::vector<double>> samples(std::size(variants));
    auto drawBatch = [&](GLuint prog, int draws) {
        glUseProgram(prog);
        glUniform1i(glGetUniformLocation(prog, "uInstanceBase"), 0);
        for (int k = 0; k < draws; ++k) {
            glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, nullptr);
            glFlush();
        }
        glFinish();
    };
    // Warm-up: compile, JIT and page in every variant once.
    for (const Variant& v : variants) {
        Result<GLuint> prog = I.program(v.model, v.shadow);
        if (!prog) return prog.takeError();
        drawBatch(*prog, 1);
    }
    for (int round = 0; round < d.rounds; ++round)
        for (size_t vi = 0; vi < std::size(variants); ++vi) {
            GLuint prog = *I.program(variants[vi].model, variants[vi].shadow);
            auto t0 = std::chrono::steady_clock::now();
            drawBatch(prog, d.drawsPerRound);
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
        out.push_back({variants[vi].name, variants[vi].textures, median});
    }
    return out;
}

}  // namespace scree
