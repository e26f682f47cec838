// Internal to render/: meshes, textures and depth maps on the GPU.
#pragma once
#include <vector>

#include "asset/Image.h"
#include "asset/Mesh.h"
#include "render/GlObjects.h"
#include "world/AssetCache.h"

namespace scree::gpu {

struct Mesh {
    gl::VertexArray vao;
    gl::Buffer vbo, ibo;
    GLsizei indexCount = 0;
};
Mesh uploadMesh(const TriMesh& m);

// A mipmapped, repeating 8-bit texture: GL_TEXTURE_2D from one image, or GL_TEXTURE_2D_ARRAY
// with one layer per image (all the size and channel count of the first).
gl::Texture uploadImages(GLenum target, const std::vector<const Image*>& layers, bool srgb);
inline gl::Texture uploadTexture(const Image& img, bool srgb) { return uploadImages(GL_TEXTURE_2D, {&img}, srgb); }

struct Material {
    gl::Texture maps[6];    // diffuse, specular, normal, cavity, detail diffuse, detail normal
    gl::Texture packed[3];  // diffuse+specular, normal+cavity, detail normal+detail diffuse
};
Material uploadMaterial(const MaterialImages& m);
// Binds a material's maps (units 0-5) and the preset arrays (units 6-8).
void bindMaterial(const Material& m, bool merged, const gl::Texture deposit[3]);

// A depth texture (array) for the shadow and shelter passes: compare mode, bilinear PCF.
gl::Texture makeDepthTexture(GLenum target, int size, int layers);

}  // namespace scree::gpu
