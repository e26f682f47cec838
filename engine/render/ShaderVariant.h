// Shader variants: the compile-time forms of the surface shaders (deposit.frag's defines; see its
// header), built on first use and cached by the renderer.
//
//   ShaderVariant v{.dropShadow = false, .mapping = 1};
//   v.name();   // "merged (4 textures), no drop shadow, triplanar"
#pragma once
#include <string>
#include <vector>

namespace scree {

enum class ShadingModel { Deposit, BasicPhong };

struct ShaderVariant {
    ShadingModel model = ShadingModel::Deposit;
    bool terrain = false;     // terrain.vert instead of mesh.vert
    bool dropShadow = true;
    bool merged = true;       // the four packed textures instead of eight
    int mapping = 0;          // 0 UV, 1 triplanar, 2 per instance
    bool shelter = false;
    bool sunShadows = false;
    bool pixelParams = false; // the instance's parameters read per pixel, not per vertex (small rocks; same picture)
    bool impostor = false;    // impostor.vert: far rocks as impostors (parameters per pixel)
    std::vector<std::string> defines() const;
    std::string name() const;  // "merged, drop shadow, triplanar, ..." for messages and the bench
};
// Every combination of the flags (BasicPhong takes only sunShadows, terrain, pixelParams and
// impostor; pixelParams and impostor are for rocks only, impostor without pixelParams).
std::vector<ShaderVariant> allShaderVariants();

}  // namespace scree
