#include "bake/BakeJob.h"

#include <chrono>
#include <filesystem>

#include "asset/Image.h"
#include "asset/MeshImport.h"
#include "asset/Subdivision.h"
#include "core/FileIO.h"
#include "core/Hash.h"
#include "core/Json.h"
#include "core/Progress.h"

namespace scree {
namespace fs = std::filesystem;

namespace {
constexpr size_t kMaxBakeInputBytes = 256u << 20;
constexpr size_t kMaxManifestBytes = 1u << 20;

struct Keys {
    std::string all, levelSet;
};

Result<Keys> keysOf(const AssetBakeRequest& q) {
    Result<std::string> mesh = readTextFile(q.mesh, kMaxBakeInputBytes);
    if (!mesh) return mesh.takeError();
    Hash64 surface;
    surface.addValue(kBakeFormatVersion).add(*mesh).add(q.import.object).addValue(q.import.generateUvs);
    if (!q.highMesh.empty()) {
        Result<std::string> high = readTextFile(q.highMesh, kMaxBakeInputBytes);
        if (!high) return high.takeError();
        surface.add("high").add(*high);
    } else {
        surface.add("limit").addValue(q.highLevel);
    }
    surface.addValue(q.levelSet.voxels).addValue(q.levelSet.exteriorBand).addValue(q.levelSet.interiorBand);
    Hash64 all = surface;
    const BakeDesc& b = q.bake;
    all.addValue(q.level).addValue(b.width).addValue(b.height).addValue(b.cavity).addValue(b.ao).addValue(b.curvature).addValue(b.normal);
    all.addValue(b.aoRays).addValue(b.aoDistance).addValue(b.cavityRadius).addValue(b.cavitySamples).addValue(b.cavityGain);
    all.addValue(b.curvatureRange).addValue(b.cageDistance).addValue(b.padding).addValue(b.seed);
    return Keys{all.hex(), surface.hex()};
}

std::string manifestPath(const AssetBakeRequest& q) { return (fs::path(q.outDir) / (q.stem + ".bake.json")).string(); }
std::string levelSetPath(const AssetBakeRequest& q) { return (fs::path(q.outDir) / (q.stem + "_high.vdb")).string(); }

// The files a valid manifest for `key` lists, all present with their recorded hashes; else empty.
std::vector<std::string> cachedFiles(const AssetBakeRequest& q, const std::string& key, std::string* vdbHash) {
    Result<std::string> text = readTextFile(manifestPath(q), kMaxManifestBytes);
    if (!text) return {};
    Json j = Json::parse(*text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return {};
    if (vdbHash && j.contains("level_set") && j["level_set"].is_object() && j["level_set"].value("hash", Json()).is_string())
        *vdbHash = j["level_set"]["hash"].get<std::string>();
    if (j.value("key", Json()) != key || !j.contains("files") || !j["files"].is_object()) return {};
    std::vector<std::string> out;
    for (const auto& [name, h] : j["files"].items()) {
        if (!h.is_string() || name.find('/') != std::string::npos) return {};
        const std::string path = (fs::path(q.outDir) / name).string();
        Result<std::string> bytes = readTextFile(path, kMaxBakeInputBytes);
        if (!bytes || hashHex(*bytes) != h.get<std::string>()) return {};
        out.push_back(path);
    }
    return out;
}
}  // namespace

Result<std::string> bakeKey(const AssetBakeRequest& q) {
    Result<Keys> k = keysOf(q);
    if (!k) return k.takeError();
    return k->all;
}

Result<AssetBakeResult> runAssetBake(const AssetBakeRequest& q, const std::function<void(const std::string&)>& onStage) {
    auto stage = [&](const std::string& s) {
        reportProgress(0.f);
        if (onStage) onStage(s);
    };
    if (q.outDir.empty() || q.stem.empty()) return makeError("bake: no output folder or name");
    if (q.stem.find('/') != std::string::npos) return makeError("bake: the output name '" + q.stem + "' holds a '/'");
    if (q.level < 0 || q.level > kMaxSubdivisionLevel || q.highLevel < 0 || q.highLevel > kMaxSubdivisionLevel)
        return makeError(q.mesh + ": subdivision levels must be within [0, " + std::to_string(kMaxSubdivisionLevel) + "]");
    Result<Keys> keys = keysOf(q);
    if (!keys) return keys.takeError();
    AssetBakeResult res;
    std::string vdbHash;
    std::vector<std::string> cached = cachedFiles(q, keys->all, &vdbHash);
    if (!q.force && !cached.empty()) {
        res.upToDate = true;
        res.written = cached;
        return res;
    }

    stage("import");
    ImportReport report;
    Result<PolyMesh> cage = importMesh(q.mesh, q.import, &report);
    if (!cage) return cage.takeError();
    res.notes = report.notes;
    stage("subdivide");
    Result<TriMesh> low = subdivide(*cage, {.level = q.level}, q.mesh);
    if (!low) return low.takeError();
    low->computeBounds();
    res.lowTriangles = low->triangleCount();

    // The level set: from the .vdb when it was made from the same surface and is intact.
    std::error_code ec;
    fs::create_directories(q.outDir, ec);
    if (ec) return makeError(q.outDir + ": cannot create the folder (" + ec.message() + ")");
    SurfaceField field;
    const std::string vdb = levelSetPath(q);
    if (!vdbHash.empty() && fs::exists(vdb, ec)) {
        Result<std::string> bytes = readTextFile(vdb, size_t(4) << 30);
        if (bytes && hashHex(*bytes) == vdbHash) {
            Result<SurfaceField> f = loadSurfaceField(vdb, keys->levelSet);
            if (f) {
                field = *f;
                res.levelSetReused = true;
            }
        }
    }
    if (!field.impl) {
        TriangleSoup high;
        if (!q.highMesh.empty()) {
            stage("import high mesh");
            ImportReport hr;
            Result<PolyMesh> h = importMesh(q.highMesh, {.object = "", .generateUvs = false}, &hr);
            if (!h) return h.takeError();
            high = surfaceOf(*h);
        } else {
            stage("subdivide high (level " + std::to_string(q.highLevel) + ")");
            Result<TriMesh> h = subdivide(*cage, {.level = q.highLevel}, q.mesh);
            if (!h) return h.takeError();
            high = surfaceOf(*h);
        }
        res.highTriangles = high.triangles.size();
        stage("level set");
        auto t0 = std::chrono::steady_clock::now();
        Result<SurfaceField> f = buildSurfaceField(high, q.levelSet);
        if (!f) return f.takeError();
        field = *f;
        res.levelSetSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    res.activeVoxels = field.activeVoxels();
    if (progressCancelled()) return makeError("bake: cancelled");
    stage("bake maps");
    Result<BakedMaps> maps = bakeMaps(*low, field, q.bake);
    if (!maps) return maps.takeError();
    res.maps = std::move(*maps);

    // Written only once everything is baked; each file atomically.
    stage("write");
    OrderedJson files = OrderedJson::object();
    auto save = [&](const char* suffix, const Image& img) -> Status {
        if (img.empty()) return okStatus();
        const std::string name = q.stem + "_" + suffix + ".png";
        const std::string path = (fs::path(q.outDir) / name).string();
        // Grey maps at 16 bits (cavity and AO gradients band at 8), the normal map at 8 as engines take it.
        if (Status s = saveImage(path, img, {.bits = img.channels == 1 ? 16 : 8}); !s) return s;
        Result<std::string> bytes = readTextFile(path, kMaxBakeInputBytes);
        if (!bytes) return bytes.takeError();
        files[name] = hashHex(*bytes);
        res.written.push_back(path);
        return okStatus();
    };
    for (auto [suffix, img] : {std::pair{"cavity", &res.maps.cavity}, {"ao", &res.maps.ao}, {"curvature", &res.maps.curvature}, {"normal", &res.maps.normal}})
        if (Status s = save(suffix, *img); !s) return s.takeError();
    OrderedJson manifest = {{"scree_bake", kBakeFormatVersion}, {"mesh", q.mesh}, {"key", keys->all}, {"files", files}};
    if (q.keepLevelSet) {
        if (!res.levelSetReused)
            if (Status s = saveSurfaceField(field, vdb, keys->levelSet); !s) return s.takeError();
        Result<std::string> bytes = readTextFile(vdb, size_t(4) << 30);
        if (!bytes) return bytes.takeError();
        manifest["level_set"] = {{"file", fs::path(vdb).filename().string()}, {"key", keys->levelSet}, {"hash", hashHex(*bytes)}};
        res.written.push_back(vdb);
    }
    if (Status s = writeFileAtomic(manifestPath(q), manifest.dump(2) + "\n"); !s) return s.takeError();
    res.written.push_back(manifestPath(q));
    return res;
}

}  // namespace scree
