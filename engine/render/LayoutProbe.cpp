#include "render/LayoutProbe.h"

#include "render/GlObjects.h"
#include "render/GpuLayout.h"
#include "render/InstanceBuffer.h"
#include "render/ShaderLibrary.h"
#include "world/World.h"

namespace scree {

Result<std::vector<float>> readBackInstanceParams(const gpu::InstanceColumns& in, const std::string& shaderDir) {
    const gpu::InstanceLayout& L = gpu::instanceLayout();
    ShaderLibrary lib(shaderDir.empty() ? defaultShaderDirectory() : shaderDir);
    Result<unsigned> program = lib.computeProgram("layout_probe.comp");
    if (!program) return program.takeError();
    const GLuint prog = *program;  // (the library deletes it)
    // One row, packed as the instance buffer packs it (every field), in a buffer of capacity 1.
    constexpr size_t cap = 1;
    std::vector<glm::vec4> cpu(cap * size_t(gpu::vec4PerRow()), glm::vec4(0.f));
    gpu::packInstanceColumns(in, cpu, cap, 0, rowfield::kAll);
    gl::Buffer rows = gl::createBuffer();
    glNamedBufferStorage(rows.id(), GLsizeiptr(cpu.size() * sizeof(glm::vec4)), cpu.data(), 0);
    gpu::Frame f{};
    f.options = glm::ivec4(0, 0, int(cap), 0);
    gl::Buffer frame = gl::createBuffer();
    glNamedBufferStorage(frame.id(), sizeof f, &f, 0);
    size_t floats = 0;
    for (const gpu::GpuField& x : L.fields()) floats += size_t(x.components);
    floats += 16 + 9;  // the model and normal matrices
    gl::Buffer out = gl::createBuffer();
    glNamedBufferStorage(out.id(), GLsizeiptr(floats * sizeof(float)), nullptr, GL_MAP_READ_BIT);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, frame.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, rows.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, out.id());
    glUseProgram(prog);
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<float> got(floats);
    glGetNamedBufferSubData(out.id(), 0, GLsizeiptr(floats * sizeof(float)), got.data());
    glUseProgram(0);
    return got;
}

}  // namespace scree
