// [SECTION] index: Packing · Terrain · Rock · Images and materials · Presets
#include "world/AssetCache.h"

#include "asset/LodChain.h"

#include <algorithm>
#include <glm/geometric.hpp>

#include "asset/MeshImport.h"
#include "asset/Subdivision.h"
#include "scatter/Scatter.h"
#include "terrain/Erosion.h"
#include "terrain/HeightmapIO.h"

namespace scree {

// [SECTION] Packing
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

// [SECTION] Terrain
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

namespace {
// A cache key from every property of a table (bit-exact numbers).
std::string keyOf(const PropertyTable& t, const void* object) {
    std::string k;
    for (const Property& p : t.properties) {
        const PropValue v = getValue(p, object);
        k += p.name;
        k += '=';
        std::visit(
            [&](const auto& x) {
                using T = std::decay_t<decltype(x)>;
                if constexpr (std::is_same_v<T, std::string>) k += x;
                else if constexpr (!std::is_same_v<T, std::monostate>) k.append(reinterpret_cast<const char*>(&x), sizeof x);
            },
            v);
        k += ';';
    }
    return k;
}
}  // namespace

std::string AssetCache::terrainKey(const Scene& scene) {
    std::string key = keyOf(terrainProperties(), &scene.terrain) + keyOf(erosionProperties(), &scene.terrain.erosion);
    if (!scene.terrainHeightmap.empty()) key += "|" + scene.resolve(scene.terrainHeightmap) + keyOf(heightmapProperties(), &scene);
    return key;
}

void AssetCache::adoptTerrain(const Scene& scene, std::shared_ptr<const Heightfield> terrain) {
    mTerrains[terrainKey(scene)] = {std::move(terrain), true};
}

Result<std::shared_ptr<const Heightfield>> AssetCache::terrain(const Scene& scene) {
    const std::string key = terrainKey(scene);
    auto it = mTerrains.find(key);
    if (it != mTerrains.end()) {
        it->second.used = true;
        return it->second.value;
    }
    Result<Heightfield> hf = buildTerrain(scene);
    if (!hf) return hf.takeError();
    ++mStats.terrainBuilds;
    auto v = std::make_shared<const Heightfield>(std::move(*hf));
    mTerrains[key] = {v, true};
    return std::shared_ptr<const Heightfield>(v);
}

// [SECTION] Rock
Result<std::shared_ptr<const RockAsset>> AssetCache::rock(const std::string& scenePath, const std::string& meshPath, int level,
                                                          const std::string& object, const std::string& where) {
    const auto key = std::make_tuple(meshPath, level, object);
    auto it = mRocks.find(key);
    if (it != mRocks.end()) {
        it->second.used = true;
        return it->second.value;
    }
    MeshImportOptions opt;
    opt.object = object;
    Result<PolyMesh> cage = importMesh(meshPath, opt);
    if (!cage) return makeError(scenePath + ": " + where + ": " + cage.error());
    // LODs: the asset's level L, L-1, and the cage's own limit surface (level 0, one quad per
    // cage face) for rocks under 20 px, where triangle count is all that matters.
    std::vector<int> levels{level};
    if (level >= 2) levels.push_back(level - 1);
    if (level >= 1) levels.push_back(0);
    auto rock = std::make_shared<RockAsset>();
    for (int l : levels) {
        Result<TriMesh> m = subdivide(*cage, {.level = l}, meshPath);
        if (!m) return makeError(scenePath + ": " + where + ": " + m.error());
        rock->lods.push_back(std::move(*m));
    }
    rock->subdivisionLods = int(rock->lods.size());
    // Below the cage: simplified levels down to about 100 triangles. Coarser ones (48, 24) kept
    // their silhouette within the pixel budget but not their shading: with so few vertices the
    // interpolated normals drift (14/255 mean error inside the rock at its switch distance).
    for (TriMesh& m : simplifiedLods(rock->lods.front(), rock->lods.back().triangleCount(), 64)) {
        if (rock->lods.size() >= size_t(kMaxRockLods)) break;
        rock->lods.push_back(std::move(m));
    }
    rock->lodErrors = lodErrors(rock->lods);
    std::vector<glm::vec3> positions;
    positions.reserve(rock->lods.front().vertices.size());
    for (const Vertex& v : rock->lods.front().vertices) positions.push_back(v.position);
    rock->radius = boundingRadiusOf(positions);
    rock->supportPoints = supportPointsOf(positions, 32);
    ++mStats.rockBuilds;
    mRocks[key] = {rock, true};
    return std::shared_ptr<const RockAsset>(rock);
}

// [SECTION] Images and materials
Result<std::shared_ptr<const Image>> AssetCache::image(const std::string& scenePath, const std::string& path, int channels) {
    const auto key = std::make_tuple(path, channels);
    auto it = mImages.find(key);
    if (it != mImages.end()) {
        it->second.used = true;
        return it->second.value;
    }
    // The file as read, then with its channel count adapted: grey maps take the first channel,
    // colour maps replicate grey.
    auto raw = mImages.find(std::make_tuple(path, 0));
    std::shared_ptr<const Image> src;
    if (raw != mImages.end()) {
        raw->second.used = true;
        src = raw->second.value;
    } else {
        Result<Image> img = loadImage(path);
        if (!img) return makeError(scenePath + ": " + img.error());
        ++mStats.imageLoads;
        src = std::make_shared<const Image>(std::move(*img));
        mImages[std::make_tuple(path, 0)] = {src, true};
    }
    if (channels == 0 || src->channels == channels) return src;
    Image out(src->width, src->height, channels);
    for (int y = 0; y < src->height; ++y)
        for (int x = 0; x < src->width; ++x) {
            const float* s = src->at(x, y);
            float* d = out.at(x, y);
            for (int c = 0; c < channels; ++c) d[c] = s[std::min(c, src->channels - 1)];
        }
    auto v = std::make_shared<const Image>(std::move(out));
    mImages[key] = {v, true};
    return std::shared_ptr<const Image>(v);
}

Result<std::shared_ptr<const MaterialImages>> AssetCache::material(const Scene& scene, const SurfaceTextures& t) {
    const std::string key = keyOf(surfaceTextureProperties(), &t) + "@" + scene.resolve(".");
    auto it = mMaterials.find(key);
    if (it != mMaterials.end()) {
        it->second.used = true;
        return it->second.value;
    }
    auto m = std::make_shared<MaterialImages>();
    struct Slot {
        const std::string* path;
        Image* img;
        int channels;
    };
    Slot slots[] = {{&t.diffuse, &m->diffuse, 3}, {&t.specular, &m->specular, 1}, {&t.normal, &m->normal, 3},
                    {&t.cavity, &m->cavity, 1},   {&t.detailDiffuse, &m->detailDiffuse, 1},
                    {&t.detailNormal, &m->detailNormal, 3}};
    for (Slot& s : slots) {
        Result<std::shared_ptr<const Image>> img = image(scene.path, scene.resolve(*s.path), s.channels);
        if (!img) return img.takeError();
        *s.img = **img;
    }
    Slot packed[] = {{&t.diffuseSpecular, &m->diffuseSpecular, 4}, {&t.normalCavity, &m->normalCavity, 4},
                     {&t.detailPacked, &m->detailPacked, 4}};
    for (Slot& s : packed) {
        if (s.path->empty()) continue;
        Result<std::shared_ptr<const Image>> img = image(scene.path, scene.resolve(*s.path), s.channels);
        if (!img) return img.takeError();
        *s.img = **img;
    }
    if (Status s = packSurfaceMaps(*m); !s) return s.takeError();
    ++mStats.materialBuilds;
    mMaterials[key] = {m, true};
    return std::shared_ptr<const MaterialImages>(m);
}

// [SECTION] Presets
Result<PresetLibrary> AssetCache::presets(const Scene& scene) {
    const std::string builtin = builtinPresetDirectory(), user = userPresetDirectory(scene.path);
    const std::string key = builtin + "|" + user + "|" + scene.depositTextures.diffuse + "|" + scene.depositTextures.normal + "|" +
                            scene.depositTextures.specular + "|" + scene.path;
    auto it = mLibraries.find(key);
    if (it != mLibraries.end()) {
        it->second.second = true;
        return it->second.first;
    }
    PresetLibrary lib;
    if (Status s = lib.addFolder(builtin, PresetOrigin::Builtin); !s) return makeError(scene.path + ": " + s.error());
    if (Status s = lib.addFolder(user, PresetOrigin::User); !s) return makeError(scene.path + ": " + s.error());
    if (!scene.depositTextures.diffuse.empty()) {
        DepositPreset legacy;
        legacy.name = kScenePreset;
        legacy.origin = PresetOrigin::Scene;
        legacy.path = scene.path;
        legacy.textures = {scene.depositTextures.diffuse, scene.depositTextures.normal, scene.depositTextures.specular, ""};
        lib.add(legacy);
    }
    ++mStats.presetLoads;
    mLibraries[key] = {lib, true};
    return lib;
}

namespace {
Status loadPresetMaps(AssetCache& cache, const DepositPreset& p, PresetImages& out) {
    auto load = [&](const std::string& rel, int channels) -> Result<Image> {
        Result<std::shared_ptr<const Image>> img = cache.image(p.path, p.resolve(rel), 0);
        if (!img) return img.takeError();
        if ((*img)->channels != channels) return firstChannels(**img, channels);
        return **img;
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
}  // namespace

Result<std::shared_ptr<const std::vector<PresetImages>>> AssetCache::presetMaps(const PresetLibrary& lib) {
    std::string key;
    for (const DepositPreset& p : lib.presets())
        key += p.name + ":" + p.resolve(p.textures.diffuse) + "," + p.resolve(p.textures.normal) + "," + p.resolve(p.textures.specular) +
               "," + p.resolve(p.textures.packed) + ";";
    auto it = mPresetMaps.find(key);
    if (it != mPresetMaps.end()) {
        it->second.used = true;
        return it->second.value;
    }
    auto maps = std::make_shared<std::vector<PresetImages>>(lib.size());
    int size = 1;
    for (size_t i = 0; i < lib.size(); ++i) {
        if (Status s = loadPresetMaps(*this, lib.presets()[i], (*maps)[i]); !s) return s.takeError();
        size = std::max({size, (*maps)[i].diffuseSpecular.width, (*maps)[i].diffuseSpecular.height});
    }
    for (PresetImages& m : *maps)
        for (Image* img : {&m.diffuseSpecular, &m.normal, &m.packed})
            if (img->width != size || img->height != size) *img = resizeImage(*img, size, size);
    ++mStats.presetMapBuilds;
    mPresetMaps[key] = {maps, true};
    return std::shared_ptr<const std::vector<PresetImages>>(maps);
}

void AssetCache::trim() {
    auto sweep = [](auto& m) {
        std::erase_if(m, [](const auto& e) { return !e.second.used; });
        for (auto& e : m) e.second.used = false;
    };
    sweep(mRocks);
    sweep(mImages);
    sweep(mMaterials);
    sweep(mTerrains);
    sweep(mPresetMaps);
    std::erase_if(mLibraries, [](const auto& e) { return !e.second.second; });
    for (auto& e : mLibraries) e.second.second = false;
}

}  // namespace scree
