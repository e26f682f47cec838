#include "scene/SceneAssets.h"

#include <glm/gtc/matrix_transform.hpp>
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
    return okStatus();
}
}  // namespace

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
    const DepositTextures& d = scene.depositTextures;
    struct Slot { const std::string* path; Image* img; int channels; };
    Slot slots[] = {{&d.diffuse, &a.depositDiffuse, 3}, {&d.normal, &a.depositNormal, 3}, {&d.specular, &a.depositSpecular, 1}};
    for (Slot& s : slots) {
        Result<Image> img = cache.get(*s.path, s.channels);
        if (!img) return img.takeError();
        *s.img = std::move(*img);
    }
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

void collectRenderInstances(const Scene& scene, const SceneAssets& a, std::vector<RenderInstance>& out) {
    out.clear();
    out.reserve(scene.instances.size() + a.scatter.instances.size());
    for (size_t i = 0; i < scene.instances.size(); ++i)
        out.push_back({a.instanceMatrices[i], scene.instanceDeposit(scene.instances[i])});
    // Instances of a layer without their own override share one parameter block.
    std::vector<DepositParams> layerParams;
    for (const ScatterLayer& L : scene.layers) {
        DepositParams p = scene.deposit;
        L.deposit.applyTo(p);
        layerParams.push_back(p);
    }
    for (const ScatterInstance& s : a.scatter.instances)
        out.push_back({s.matrix(), s.overrideIndex < 0 ? layerParams[s.layer] : scene.scatteredDeposit(s)});
}

}  // namespace scree
