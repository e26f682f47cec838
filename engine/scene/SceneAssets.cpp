#include "scene/SceneAssets.h"

#include <glm/gtc/matrix_transform.hpp>
#include <map>

#include "asset/ObjImport.h"
#include "asset/Subdivision.h"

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

Result<SceneAssets> loadSceneAssets(const Scene& scene) {
    SceneAssets a;
    std::string meshPath = scene.resolve(scene.asset.mesh);
    Result<PolyMesh> cage = importObj(meshPath);
    if (!cage) return makeError(scene.path + ": asset.mesh: " + cage.error());
    Result<TriMesh> rock = subdivide(*cage, {.level = scene.asset.subdivision}, meshPath);
    if (!rock) return makeError(scene.path + ": asset.mesh: " + rock.error());
    a.rock = std::move(*rock);

    ImageCache cache(scene);
    if (Status s = loadMaterial(cache, scene.asset.textures, a.rockMaps); !s) return s.takeError();
    if (scene.hasTerrain) {
        a.terrain = Heightfield::generate(scene.terrain);
        a.terrainMesh = a.terrain->buildMesh(scene.terrain.textureTiling);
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
    return a;
}

}  // namespace scree
