#include "render/GpuResources.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace scree::gpu {

Mesh uploadMesh(const TriMesh& m) {
    Mesh g;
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

Material uploadMaterial(const MaterialImages& m) {
    Material g;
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

void bindMaterial(const Material& m, bool merged, const gl::Texture deposit[3]) {
    if (merged) {
        glBindTextureUnit(0, m.packed[0].id());
        glBindTextureUnit(2, m.packed[1].id());
        glBindTextureUnit(5, m.packed[2].id());
    } else {
        for (GLuint i = 0; i < 6; ++i) glBindTextureUnit(i, m.maps[i].id());
    }
    for (GLuint i = 0; i < 3; ++i) glBindTextureUnit(6 + i, deposit[i].id());
}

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

}  // namespace scree::gpu
