#include "render/FillProbe.h"

#include <chrono>
#include <glm/geometric.hpp>

#include "render/GpuLayout.h"
#include "render/GpuResources.h"
#include "render/InstanceBuffer.h"
#include "render/RenderTargetImpl.h"
#include "render/ShaderLibrary.h"

namespace scree {

struct FillProbe::Impl {
    explicit Impl(std::string dir) : shaders(std::move(dir)) {}
    ShaderLibrary shaders;
    gpu::Mesh quad;
    gpu::Material material;
    gl::Texture deposit[3];
    gl::Buffer frame, instances, visible;
    gl::Texture shadowMap, shelterMaps;
    gl::Framebuffer shelterFbo;
    RenderTarget::Impl target;
};

FillProbe::FillProbe() = default;
FillProbe::~FillProbe() = default;
int FillProbe::width() const { return mImpl->target.width; }
int FillProbe::height() const { return mImpl->target.height; }

Result<std::unique_ptr<FillProbe>> FillProbe::create(const World& w, int width, int height, const std::string& shaderDir) {
    std::unique_ptr<FillProbe> probe(new FillProbe());
    probe->mImpl = std::make_unique<Impl>(shaderDir.empty() ? defaultShaderDirectory() : shaderDir);
    Impl& I = *probe->mImpl;
    // A full-screen quad, tilted normal so the deposit mask varies across it, UVs tiling 4x.
    TriMesh quad;
    glm::vec3 n = glm::normalize(glm::vec3(0.f, 0.7f, 0.7f));
    glm::vec4 t(1.f, 0.f, 0.f, 1.f);
    quad.vertices = {{{-1, -1, 0.5f}, n, t, {0, 0}}, {{1, -1, 0.5f}, n, t, {4, 0}}, {{1, 1, 0.5f}, n, t, {4, 4}}, {{-1, 1, 0.5f}, n, t, {0, 4}}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    I.quad = gpu::uploadMesh(quad);
    I.material = gpu::uploadMaterial(w.rockMaps());
    std::vector<const Image*> ds, nm, pk;
    for (const PresetImages& m : w.presetMaps()) {
        ds.push_back(&m.diffuseSpecular);
        nm.push_back(&m.normal);
        pk.push_back(&m.packed);
    }
    if (ds.empty()) return makeError("the fill probe needs the deposit presets");
    I.deposit[0] = gpu::uploadImages(GL_TEXTURE_2D_ARRAY, ds, true);
    I.deposit[1] = gpu::uploadImages(GL_TEXTURE_2D_ARRAY, nm, false);
    I.deposit[2] = gpu::uploadImages(GL_TEXTURE_2D_ARRAY, pk, false);
    // The snow preset's parameters (the article's look), on layer 0 of the shelter maps: row 0
    // mapped by UV, row 1 triplanar.
    const int snow = std::max(0, w.presets().indexOf("snow"));
    const DepositParams p = w.presets().presets()[size_t(snow)].params;
    constexpr size_t cap = 2;
    std::vector<glm::vec4> cpu(cap * size_t(gpu::vec4PerRow()), glm::vec4(0.f));
    for (int row = 0; row < 2; ++row)
        gpu::packInstanceColumns({glm::mat4(1.f), p, snow, row == 0 ? DepositMapping::Uv : DepositMapping::Triplanar,
                                  w.presetMaps()[size_t(snow)].packedColor, 0},
                                 cpu, cap, size_t(row), rowfield::kAll);
    I.instances = gl::createBuffer();
    glNamedBufferStorage(I.instances.id(), GLsizeiptr(cpu.size() * sizeof(glm::vec4)), cpu.data(), 0);
    const uint32_t visibleIds[2] = {0, 1};
    I.visible = gl::createBuffer();
    glNamedBufferStorage(I.visible.id(), sizeof visibleIds, visibleIds, 0);
    I.shadowMap = gpu::makeDepthTexture(GL_TEXTURE_2D, 256, 1);
    I.shelterMaps = gpu::makeDepthTexture(GL_TEXTURE_2D_ARRAY, 1024, kMaxShelterMaps);
    I.shelterFbo = gl::createFramebuffer();
    for (int l = 0; l < kMaxShelterMaps; ++l) {
        glNamedFramebufferTextureLayer(I.shelterFbo.id(), GL_DEPTH_ATTACHMENT, I.shelterMaps.id(), 0, l);
        float one = 1.f;
        glClearNamedFramebufferfv(I.shelterFbo.id(), GL_DEPTH, 0, &one);
    }
    gpu::Frame f{};
    f.view = f.proj = f.viewProj = glm::mat4(1.f);
    f.cameraPos = {0, 0, 5, 1};
    f.sunDirection = glm::vec4(glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f)), 0);
    f.sunColor = {2, 2, 2, 0};
    f.skyColor = {0.3f, 0.35f, 0.4f, 0};
    f.groundColor = {0.1f, 0.1f, 0.1f, 0};
    f.options = glm::ivec4(0, 0, int(cap), 0);
    for (int l = 0; l < kMaxShelterMaps; ++l) {
        f.shelterViewProj[l] = glm::mat4(1.f);  // the quad lies inside the map: every lookup is taken
        f.shelterParams[l] = glm::vec4(1.f / 1024.f, 0.01f, 0.0005f, 0.f);
    }
    I.frame = gl::createBuffer();
    glNamedBufferStorage(I.frame.id(), sizeof f, &f, 0);
    // Single-sample target with depth attached (docs/ARCHITECTURE.md, "Measuring on these machines": without depth llvmpipe skips draws
    // that a later full-tile draw covers).
    if (Status s = I.target.ensure(width, height, 1); !s) return s.takeError();
    return probe;
}

Result<double> FillProbe::run(const ShaderVariant& v, int draws) {
    Impl& I = *mImpl;
    Result<unsigned> prog = I.shaders.program("mesh.vert", v.model == ShadingModel::BasicPhong ? "basic_phong.frag" : "deposit.frag", v.defines());
    if (!prog) return prog.takeError();
    glBindFramebuffer(GL_FRAMEBUFFER, I.target.drawFbo());
    glViewport(0, 0, I.target.width, I.target.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);  // every draw shades every pixel
    glDisable(GL_CULL_FACE);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, I.frame.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, I.instances.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, I.visible.id());
    glBindTextureUnit(11, I.shadowMap.id());
    glBindTextureUnit(12, I.shelterMaps.id());
    gpu::bindMaterial(I.material, v.merged, I.deposit);
    glBindVertexArray(I.quad.vao.id());
    glUseProgram(*prog);
    // The triplanar rows read instance 1 (its mapping flag set), the others instance 0.
    glUniform1i(glGetUniformLocation(*prog, "uVisibleBase"), v.mapping == 1 ? 1 : 0);
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < draws; ++k) {
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, nullptr);
        glFlush();
    }
    glFinish();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDepthFunc(GL_LESS);
    return s;
}

}  // namespace scree
