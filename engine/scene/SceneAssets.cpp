#include "scene/SceneAssets.h"

#include <glm/gtc/matrix_transform.hpp>
#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <map>

#include "asset/ObjImport.h"
#include "asset/Subdivision.h"
#include "core/Rng.h"
#include "terrain/Erosion.h"
#include "terrain/HeightmapIO.h"

namespace scree {

glm::mat4 instanceMatrix(const Instance& inst, const Heightfield* terrain) {
    glm::vec3 p = inst.position;
    if (inst.anchor == Anchor::Terrain && terrain) p.y += terrain->height(p.x, p.z);
    glm::mat4 m = glm::translate(glm::mat4(1.f), p);
    m = glm::rotate(m, glm::radians(inst.rotation.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(inst.rotation.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(inst.rotation.x), glm::vec3(1, 0, 0));
    return glm::scale(m, inst.scale);
}

namespace {
class ImageCache {
public:
    explicit ImageCache(const Scene& s) : mScene(s) {}
    Result<Image> get(const std::string& relative, int channels) {
        std::string path = mScene.resolve(relative);
        auto it = mCache.find(path);
        if (it == mCache.end()) {
            Result<Image> img = loadImage(path);
            if (!img) return makeError(mScene.path + ": " + img.error());
            it = mCache.emplace(path, std::move(*img)).first;
        }
        const Image& src = it->second;
        if (src.channels == channels) return src;
        // Adapt the channel count: grey maps take the first channel, colour maps replicate grey.
        Image out(src.width, src.height, channels);
        for (int y = 0; y < src.height; ++y)
            for (int x = 0; x < src.width; ++x) {
                const float* s = src.at(x, y);
                float* d = out.at(x, y);
                for (int c = 0; c < channels; ++c) d[c] = s[std::min(c, src.channels - 1)];
            }
        return out;
    }

private:
    const Scene& mScene;
    std::map<std::string, Image> mCache;
};

Status loadPresetMaps(const DepositPreset& p, PresetImages& out) {
    auto load = [&](const std::string& rel, int channels) -> Result<Image> {
        Result<Image> img = loadImage(p.resolve(rel));
        if (!img) return makeError(p.path + ": " + img.error());
        if (img->channels != channels) return firstChannels(*img, channels);
        return img;
    };
    Result<Image> diffuse = load(p.textures.diffuse, 3), normal = load(p.textures.normal, 3), spec = load(p.textures.specular, 1);
    if (!diffuse) return diffuse.takeError();
    if (!normal) return normal.takeError();
    if (!spec) return spec.takeError();
    if (spec->width != diffuse->width || spec->height != diffuse->height) *spec = resizeImage(*spec, diffuse->width, diffuse->height);
    Result<Image> ds = appendChannels(*diffuse, *spec);
    if (!ds) return makeError(p.path + ": " + ds.error());
    out.diffuseSpecular = std::move(*ds);
    out.packedColor = packedDepositColor(*diffuse);
    if (!p.textures.packed.empty()) {
        Result<Image> packed = load(p.textures.packed, 4);
        if (!packed) return packed.takeError();
        out.packed = std::move(*packed);
    } else {
        Result<Image> packed = packDepositTexture(*diffuse, *normal);
        if (!packed) return makeError(p.path + ": " + packed.error());
        out.packed = std::move(*packed);
    }
    out.normal = std::move(*normal);
    return okStatus();
}

Status loadMaterial(ImageCache& cache, const SurfaceTextures& t, MaterialImages& out) {
    struct Slot { const std::string* path; Image* img; int channels; };
    Slot slots[] = {{&t.diffuse, &out.diffuse, 3}, {&t.specular, &out.specular, 1}, {&t.normal, &out.normal, 3},
                    {&t.cavity, &out.cavity, 1},   {&t.detailDiffuse, &out.detailDiffuse, 1},
                    {&t.detailNormal, &out.detailNormal, 3}};
    for (Slot& s : slots) {
        Result<Image> img = cache.get(*s.path, s.channels);
        if (!img) return img.takeError();
        *s.img = std::move(*img);
    }
    Slot packed[] = {{&t.diffuseSpecular, &out.diffuseSpecular, 4}, {&t.normalCavity, &out.normalCavity, 4},
                     {&t.detailPacked, &out.detailPacked, 4}};
    for (Slot& s : packed) {
        if (s.path->empty()) continue;
        Result<Image> img = cache.get(*s.path, s.channels);
        if (!img) return img.takeError();
        *s.img = std::move(*img);
    }
    return packSurfaceMaps(out);
}
}  // namespace

glm::vec3 packedDepositColor(const Image& d) {
    glm::dvec3 sum(0.0);
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const float* p = d.at(x, y);
            sum += glm::dvec3(srgbToLinear(p[0]), srgbToLinear(p[std::min(1, d.channels - 1)]), srgbToLinear(p[std::min(2, d.channels - 1)]));
        }
    return glm::vec3(2.0 * sum / std::max(1.0, double(d.width) * d.height));
}

Result<Image> packDepositTexture(const Image& d, const Image& normal) {
    const glm::vec3 c = packedDepositColor(d);
    const float meanLum2 = std::max(1e-4f, 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z);  // twice the mean
    Image grey(d.width, d.height, 1);
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const float* p = d.at(x, y);
            float l = 0.2126f * srgbToLinear(p[0]) + 0.7152f * srgbToLinear(p[std::min(1, d.channels - 1)]) +
                      0.0722f * srgbToLinear(p[std::min(2, d.channels - 1)]);
            grey.at(x, y)[0] = std::clamp(l / meanLum2, 0.f, 1.f);
        }
    Image n = normal.width == d.width && normal.height == d.height ? normal : resizeImage(normal, d.width, d.height);
    return appendChannels(firstChannels(n, 3), grey);
}

Status packSurfaceMaps(MaterialImages& m) {
    auto pack = [](Image& out, const Image& rgb, const Image& a) -> Status {
        if (!out.empty()) return okStatus();
        Image b = a.width == rgb.width && a.height == rgb.height ? a : resizeImage(a, rgb.width, rgb.height);
        Result<Image> r = appendChannels(firstChannels(rgb, 3), firstChannels(b, 1));
        if (!r) return r.takeError();
        out = std::move(*r);
        return okStatus();
    };
    if (Status s = pack(m.diffuseSpecular, m.diffuse, m.specular); !s) return s;
    if (Status s = pack(m.normalCavity, m.normal, m.cavity); !s) return s;
    return pack(m.detailPacked, m.detailNormal, m.detailDiffuse);
}

Result<Heightfield> buildTerrain(const Scene& scene) {
    if (scene.terrainHeightmap.empty()) return Heightfield::generate(scene.terrain);
    Result<Heightfield> hf = loadHeightmap(scene.resolve(scene.terrainHeightmap), scene.heightmapImport);
    if (!hf) return makeError(scene.path + ": terrain.heightmap: " + hf.error());
    const ErosionDesc& e = scene.terrain.erosion;
    if (e.droplets > 0 || e.thermalIterations > 0) {
        std::vector<float> posts = hf->posts();
        ErosionDesc ed = e;
        ed.seed = mixedErosionSeed(scene.terrain.seed, e.seed);  // as Heightfield::generate
        if (ed.droplets > 0) erodeHydraulic(posts, hf->resolution(), hf->spacing(), ed);
        if (ed.thermalIterations > 0) erodeThermal(posts, hf->resolution(), hf->spacing(), ed);
        *hf = Heightfield::fromPosts(hf->resolution(), hf->size(), std::move(posts));
    }
    return hf;
}

Result<SceneAssets> loadSceneAssets(const Scene& scene) {
    SceneAssets a;
    std::string meshPath = scene.resolve(scene.asset.mesh);
    Result<PolyMesh> cage = importObj(meshPath);
    if (!cage) return makeError(scene.path + ": asset.mesh: " + cage.error());
    // LODs: the asset's level L, L-1, and the cage's own limit surface (level 0, one quad per
    // cage face) for rocks under 20 px, where triangle count is all that matters.
    std::vector<int> levels{scene.asset.subdivision};
    if (scene.asset.subdivision >= 2) levels.push_back(scene.asset.subdivision - 1);
    if (scene.asset.subdivision >= 1) levels.push_back(0);
    for (int level : levels) {
        Result<TriMesh> rock = subdivide(*cage, {.level = level}, meshPath);
        if (!rock) return makeError(scene.path + ": asset.mesh: " + rock.error());
        a.rockLods.push_back(std::move(*rock));
    }
    a.rock = a.rockLods.front();
    std::vector<glm::vec3> positions;
    positions.reserve(a.rock.vertices.size());
    for (const Vertex& v : a.rock.vertices) positions.push_back(v.position);
    a.rockRadius = boundingRadiusOf(positions);

    ImageCache cache(scene);
    if (Status s = loadMaterial(cache, scene.asset.textures, a.rockMaps); !s) return s.takeError();
    if (scene.hasTerrain) {
        Result<Heightfield> field = buildTerrain(scene);
        if (!field) return field.takeError();
        a.terrain = std::move(*field);
        const SurfaceTextures& tt = scene.terrainTextures.diffuse.empty() ? scene.asset.textures : scene.terrainTextures;
        if (Status s = loadMaterial(cache, tt, a.terrainMaps); !s) return s.takeError();
    }
    // Presets: the built-in folder, the user's folder next to the scene, and a legacy scene's own.
    if (Status s = a.presets.addFolder(builtinPresetDirectory(), PresetOrigin::Builtin); !s) return makeError(scene.path + ": " + s.error());
    if (Status s = a.presets.addFolder(userPresetDirectory(scene.path), PresetOrigin::User); !s) return makeError(scene.path + ": " + s.error());
    if (!scene.depositTextures.diffuse.empty()) {
        DepositPreset legacy;
        legacy.name = kScenePreset;
        legacy.origin = PresetOrigin::Scene;
        legacy.path = scene.path;
        legacy.textures = {scene.depositTextures.diffuse, scene.depositTextures.normal, scene.depositTextures.specular, ""};
        a.presets.add(legacy);
    }
    if (Status s = scene.checkPresets(a.presets); !s) return s.takeError();
    // Every preset's maps, at one size (the largest), for the renderer's texture arrays.
    a.presetMaps.resize(a.presets.size());
    int size = 1;
    for (size_t i = 0; i < a.presets.size(); ++i) {
        if (Status s = loadPresetMaps(a.presets.presets()[i], a.presetMaps[i]); !s) return s.takeError();
        size = std::max({size, a.presetMaps[i].diffuseSpecular.width, a.presetMaps[i].diffuseSpecular.height});
    }
    for (PresetImages& m : a.presetMaps)
        for (Image* img : {&m.diffuseSpecular, &m.normal, &m.packed})
            if (img->width != size || img->height != size) *img = resizeImage(*img, size, size);
    a.instanceMatrices.reserve(scene.instances.size());
    for (const Instance& inst : scene.instances)
        a.instanceMatrices.push_back(instanceMatrix(inst, a.terrain ? &*a.terrain : nullptr));
    a.layerMasks.resize(scene.layers.size());
    for (size_t i = 0; i < scene.layers.size(); ++i) {
        if (scene.layers[i].densityMask.empty()) continue;
        Result<Image> img = cache.get(scene.layers[i].densityMask, 1);
        if (!img) return img.takeError();
        a.layerMasks[i] = std::move(*img);
    }
    if (Status s = rescatter(scene, a); !s) return s.takeError();
    return a;
}

Status rescatter(const Scene& scene, SceneAssets& a) {
    ScatterInput in;
    in.cache = a.scatterCache.get();
    in.terrain = a.terrain ? &*a.terrain : nullptr;
    in.assetRadius = a.rockRadius;
    std::vector<glm::vec3> positions;
    positions.reserve(a.rock.vertices.size());
    for (const Vertex& v : a.rock.vertices) positions.push_back(v.position);
    in.supportPoints = supportPointsOf(positions, 32);
    for (size_t i = 0; i < scene.layers.size(); ++i)
        in.masks.push_back(i < a.layerMasks.size() && !a.layerMasks[i].empty() ? &a.layerMasks[i] : nullptr);
    Result<ScatterResult> r = scatterLayers(scene.layers, in);
    if (!r) return makeError(scene.path + ": " + r.error());
    a.scatter = std::move(*r);
    return okStatus();
}

namespace {
RenderInstance renderInstance(const glm::mat4& m, const ResolvedDeposit& r, const ResolvedDeposit& unvaried) {
    RenderInstance ri;
    ri.model = m;
    ri.deposit = r.params;
    ri.preset = std::max(r.preset, 0);
    ri.shelterDirection = glm::length(unvaried.params.direction) > 1e-6f ? glm::normalize(unvaried.params.direction) : glm::vec3(0, 1, 0);
    return ri;
}
}  // namespace

RenderInstance terrainRenderInstance(const Scene& scene, const SceneAssets& a) {
    ResolvedDeposit r = scene.terrainDepositParams(a.presets);
    return renderInstance(glm::mat4(1.f), r, r);
}

void collectRenderInstances(const Scene& scene, const SceneAssets& a, std::vector<RenderInstance>& out) {
    out.clear();
    out.reserve(scene.instances.size() + a.scatter.instances.size());
    for (size_t i = 0; i < scene.instances.size(); ++i) {
        ResolvedDeposit r = scene.instanceDeposit(scene.instances[i], a.presets);
        out.push_back(renderInstance(a.instanceMatrices[i], r, r));
    }
    // A layer's parameters before variation and instance overrides: resolved once per layer.
    std::vector<ResolvedDeposit> layerBase;
    for (const ScatterLayer& L : scene.layers) layerBase.push_back(scene.resolveDeposit(a.presets, {&L.deposit}));
    for (const ScatterInstance& s : a.scatter.instances) {
        const ScatterLayer& L = scene.layers[s.layer];
        const ResolvedDeposit& base = layerBase[s.layer];
        if (s.overrideIndex < 0) {  // the common case: the layer's block, varied (no lookups)
            ResolvedDeposit r = base;
            L.variation.apply(r.params, L.seed, s.id);
            out.push_back(renderInstance(s.matrix(), r, base));
            continue;
        }
        ResolvedDeposit r = scene.scatteredDeposit(s, a.presets);
        // The shelter map follows the direction an override names, not the jitter.
        ResolvedDeposit unvaried = scene.resolveDeposit(a.presets, {&L.deposit, &L.overrides[size_t(s.overrideIndex)].deposit});
        out.push_back(renderInstance(s.matrix(), r, unvaried));
    }
}

}  // namespace scree
