#include "render/ShaderVariant.h"

namespace scree {

std::vector<std::string> ShaderVariant::defines() const {
    std::vector<std::string> d;
    if (sunShadows) d.push_back("SUN_SHADOWS");
    if (pixelParams) d.push_back("PIXEL_PARAMS");
    if (impostor) d.push_back("IMPOSTOR");
    if (terrain) d.push_back("TERRAIN");
    if (model == ShadingModel::BasicPhong) return d;
    if (dropShadow) d.push_back("DROP_SHADOW");
    if (merged) d.push_back("MERGED");
    d.push_back("MAPPING " + std::to_string(mapping));
    if (shelter) d.push_back("SHELTER");
    return d;
}

std::string ShaderVariant::name() const {
    const char* perPixel = impostor ? ", impostor" : pixelParams ? ", params per pixel" : "";
    if (model == ShadingModel::BasicPhong) return std::string("BasicPhong") + (sunShadows ? ", sun shadows" : "") + perPixel;
    std::string n = merged ? "merged (4 textures)" : "8 textures";
    n += dropShadow ? ", drop shadow" : ", no drop shadow";
    n += mapping == 0 ? ", UV" : mapping == 1 ? ", triplanar" : ", UV/triplanar per instance";
    if (shelter) n += ", shelter";
    if (sunShadows) n += ", sun shadows";
    return n + perPixel;
}

std::vector<ShaderVariant> allShaderVariants() {
    std::vector<ShaderVariant> out;
    for (bool terrain : {false, true})
        for (int form : {0, 1, 2}) {  // per vertex, params per pixel, impostor
            const bool perPixel = form == 1, impostor = form == 2;
            if (terrain && form != 0) continue;
            for (bool sun : {false, true}) {
                out.push_back({.model = ShadingModel::BasicPhong, .terrain = terrain, .sunShadows = sun, .pixelParams = perPixel, .impostor = impostor});
                for (bool drop : {false, true})
                    for (bool merged : {false, true})
                        for (int mapping : {0, 1, 2})
                            for (bool shelter : {false, true})
                                out.push_back({.model = ShadingModel::Deposit, .terrain = terrain, .dropShadow = drop, .merged = merged,
                                               .mapping = mapping, .shelter = shelter, .sunShadows = sun, .pixelParams = perPixel,
                                               .impostor = impostor});
            }
        }
    return out;
}

}  // namespace scree
