#include "export/LevelExport.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_precision.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "asset/Image.h"
#include "core/FileIO.h"
#include "core/Progress.h"
#include "export/ExportCommon.h"
#include "scene/DepositResolution.h"

namespace scree {
namespace {

using json = nlohmann::json;

constexpr int kFloat = 5126, kUShort = 5123, kUInt = 5125, kUByte = 5121;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

json paramJson(size_t i, const DepositParams& p) {
    float v[3];
    const int n = exportParamValues(i, p, v);
    const Property& prop = depositProperties().properties[i];
    if (prop.type == PropType::Int || prop.type == PropType::Enum) return int(v[0]);
    if (n == 1) return double(v[0]);
    json a = json::array();
    for (int c = 0; c < n; ++c) a.push_back(double(v[c]));
    return a;
}

json allParamsJson(const DepositParams& p) {
    json o = json::object();
    for (size_t i = 0; i < depositProperties().size(); ++i) o[depositProperties().properties[i].name] = paramJson(i, p);
    return o;
}

json vec3Json(const glm::vec3& v) { return json::array({double(v.x), double(v.y), double(v.z)}); }

// ---- the glTF being written ----------------------------------------------------------------

struct Writer {
    json doc;
    std::string bin;
    std::map<std::string, int> imageOfPath;  // a file used twice is stored once

    Writer() {
        for (const char* k : {"buffers", "bufferViews", "accessors", "meshes", "materials", "textures", "images", "samplers",
                              "nodes", "cameras"})
            doc[k] = json::array();
    }
    int push(const char* array, json v) {
        doc[array].push_back(std::move(v));
        return int(doc[array].size()) - 1;
    }
    int view(const void* data, size_t bytes, int target = 0) {
        while (bin.size() % 4) bin.push_back('\0');
        json v{{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
        if (target) v["target"] = target;
        bin.append(static_cast<const char*>(data), bytes);
        return push("bufferViews", std::move(v));
    }
    int accessor(const void* data, size_t count, int component, const char* type, int target = 0, bool minMax = false,
                 int components = 0) {
        const size_t size = component == kFloat || component == kUInt ? 4 : component == kUShort ? 2 : 1;
        const int n = components ? components : std::string(type) == "SCALAR" ? 1 : type[3] - '0';
        const int v = view(data, count * size * size_t(n), target);
        json a{{"bufferView", v}, {"componentType", component}, {"count", count}, {"type", type}};
        if (minMax && component == kFloat) {
            const float* f = static_cast<const float*>(data);
            std::vector<double> lo(size_t(n), 1e300), hi(size_t(n), -1e300);
            for (size_t i = 0; i < count; ++i)
                for (int c = 0; c < n; ++c) {
                    lo[size_t(c)] = std::min(lo[size_t(c)], double(f[i * size_t(n) + size_t(c)]));
                    hi[size_t(c)] = std::max(hi[size_t(c)], double(f[i * size_t(n) + size_t(c)]));
                }
            a["min"] = lo;
            a["max"] = hi;
        }
        return push("accessors", std::move(a));
    }
    int texture(const std::string& path, const Image& img) {
        if (img.width <= 0 || img.height <= 0) return -1;
        const std::string key = path.empty() ? "" : path;
        if (!key.empty()) {
            auto it = imageOfPath.find(key);
            if (it != imageOfPath.end()) return push("textures", json{{"sampler", 0}, {"source", it->second}});
        }
        auto [bytes, mime] = exportImageBytes(path, img);
        const int v = view(bytes.data(), bytes.size());
        json im{{"bufferView", v}, {"mimeType", mime}};
        if (!path.empty()) im["name"] = std::filesystem::path(path).filename().string();
        const int image = push("images", std::move(im));
        if (!key.empty()) imageOfPath[key] = image;
        return push("textures", json{{"sampler", 0}, {"source", image}});
    }
};

// A unit vector for the validator (it wants |n| = 1 within 0.00005), never zero.
glm::vec3 unit(glm::vec3 v, glm::vec3 fallback) {
    const float l = glm::length(v);
    return l > 1e-12f && std::isfinite(l) ? v / l : fallback;
}

// Normals and tangents as normalised signed bytes (KHR_mesh_quantization, as gltfpack writes
// them: within half a degree, 8 bytes a vertex instead of 28); positions and uv stay floats.
glm::i8vec4 snorm8(glm::vec3 v, float w) {
    const glm::ivec3 q(glm::round(v * 127.f));
    return glm::i8vec4(int8_t(q.x), int8_t(q.y), int8_t(q.z), int8_t(std::lround(w * 127.f)));
}
json snormAccessors(Writer& w, const std::vector<glm::i8vec4>& nrm, const std::vector<glm::i8vec4>& tan) {
    const int nv = w.view(nrm.data(), nrm.size() * 4, kArrayBuffer), tv = w.view(tan.data(), tan.size() * 4, kArrayBuffer);
    w.doc["bufferViews"][size_t(nv)]["byteStride"] = 4;
    return json{{"NORMAL", w.push("accessors", json{{"bufferView", nv}, {"componentType", 5120}, {"normalized", true}, {"count", nrm.size()}, {"type", "VEC3"}})},
                {"TANGENT", w.push("accessors", json{{"bufferView", tv}, {"componentType", 5120}, {"normalized", true}, {"count", tan.size()}, {"type", "VEC4"}})}};
}

int writeMesh(Writer& w, const TriMesh& m, const std::string& name, int material) {
    const size_t n = m.vertices.size();
    std::vector<float> pos, uv;
    std::vector<glm::i8vec4> nrm, tan;
    pos.reserve(n * 3), nrm.reserve(n), tan.reserve(n), uv.reserve(n * 2);
    for (const Vertex& v : m.vertices) {
        const glm::vec3 N = unit(v.normal, glm::vec3(0.f, 1.f, 0.f));
        glm::vec3 T = glm::vec3(v.tangent) - N * glm::dot(N, glm::vec3(v.tangent));
        T = unit(T, unit(glm::cross(std::abs(N.x) < 0.9f ? glm::vec3(1.f, 0.f, 0.f) : glm::vec3(0.f, 1.f, 0.f), N), glm::vec3(1.f, 0.f, 0.f)));
        pos.insert(pos.end(), {v.position.x, v.position.y, v.position.z});
        nrm.push_back(snorm8(N, 0.f));
        tan.push_back(snorm8(T, v.tangent.w < 0.f ? -1.f : 1.f));
        uv.insert(uv.end(), {v.uv.x, v.uv.y});  // Scree samples an image's top row at v = 0, as glTF does
    }
    json attrs = snormAccessors(w, nrm, tan);
    attrs["POSITION"] = w.accessor(pos.data(), n, kFloat, "VEC3", kArrayBuffer, true);
    attrs["TEXCOORD_0"] = w.accessor(uv.data(), n, kFloat, "VEC2", kArrayBuffer);
    int indices;
    if (n <= 65535) {  // 65535 is glTF's primitive restart value: never an index
        std::vector<uint16_t> i16(m.indices.begin(), m.indices.end());
        indices = w.accessor(i16.data(), i16.size(), kUShort, "SCALAR", kElementArrayBuffer);
    } else {
        indices = w.accessor(m.indices.data(), m.indices.size(), kUInt, "SCALAR", kElementArrayBuffer);
    }
    json prim{{"attributes", attrs}, {"indices", indices}, {"mode", 4}};
    if (material >= 0) prim["material"] = material;
    return w.push("meshes", json{{"name", name}, {"primitives", json::array({prim})}});
}

// A chunk of the heightfield, posts [i0, i1] x [j0, j1]: positions, uv = xz * tiling, and the
// normal and tangent as the renderer's terrain.vert computes them, as normalised signed bytes
// (KHR_mesh_quantization: 8 bytes instead of 28, within half a degree). Chunks of one size share
// one index accessor.
int writeTerrainChunk(Writer& w, const Heightfield& h, int i0, int j0, int i1, int j1, float tiling, const std::string& name,
                      int material, std::map<std::pair<int, int>, int>& sharedIndices) {
    const int res = h.resolution();
    const float s = h.spacing(), x0 = -h.size() * 0.5f;
    auto post = [&](int i, int j) { return h.post(std::clamp(i, 0, res - 1), std::clamp(j, 0, res - 1)); };
    const int cols = i1 - i0 + 1, rowsN = j1 - j0 + 1;
    const size_t n = size_t(cols) * size_t(rowsN);
    std::vector<float> pos, uv;
    std::vector<glm::i8vec4> nrm, tan;
    pos.reserve(n * 3), uv.reserve(n * 2), nrm.reserve(n), tan.reserve(n);
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const float hl = post(i - 1, j), hr = post(i + 1, j), hd = post(i, j - 1), hu = post(i, j + 1);
            const glm::vec3 p(x0 + float(i) * s, post(i, j), x0 + float(j) * s);
            const glm::vec3 N = glm::normalize(glm::vec3(-(hr - hl), 2.f * s, -(hu - hd)));
            glm::vec3 T(1.f, (hr - hl) / (2.f * s), 0.f);
            T = glm::normalize(T - N * glm::dot(N, T));
            pos.insert(pos.end(), {p.x, p.y, p.z});
            uv.insert(uv.end(), {p.x * tiling, p.z * tiling});
            nrm.push_back(snorm8(N, 0.f));
            tan.push_back(snorm8(T, -1.f));  // w = -1: see Heightfield::buildMesh
        }
    json attrs = snormAccessors(w, nrm, tan);
    attrs["POSITION"] = w.accessor(pos.data(), n, kFloat, "VEC3", kArrayBuffer, true);
    attrs["TEXCOORD_0"] = w.accessor(uv.data(), n, kFloat, "VEC2", kArrayBuffer);
    int& indices = sharedIndices[{cols, rowsN}];
    if (indices == 0) {
        std::vector<uint16_t> idx;
        for (int j = 0; j + 1 < rowsN; ++j)
            for (int i = 0; i + 1 < cols; ++i) {
                const uint16_t a = uint16_t(j * cols + i), b = uint16_t(a + 1), c = uint16_t(a + cols), d = uint16_t(c + 1);
                idx.insert(idx.end(), {a, c, b, b, c, d});  // counter-clockwise seen from above
            }
        indices = w.accessor(idx.data(), idx.size(), kUShort, "SCALAR", kElementArrayBuffer) + 1;
    }
    json prim{{"attributes", attrs}, {"indices", indices - 1}, {"mode", 4}, {"material", material}};
    return w.push("meshes", json{{"name", name}, {"primitives", json::array({prim})}});
}

struct MaterialSet {
    int material = -1;
    json textures = json::object();
};

MaterialSet writeMaterial(Writer& w, const std::string& name, const SurfaceTextures& paths, const Scene& scene,
                          const MaterialImages& maps, float glossiness) {
    auto path = [&](const std::string& p) { return p.empty() ? std::string() : scene.resolve(p); };
    MaterialSet m;
    const int diffuse = w.texture(path(paths.diffuse), maps.diffuse);
    const int specular = w.texture(path(paths.specular), maps.specular);
    const int normal = w.texture(path(paths.normal), maps.normal);
    const int cavity = w.texture(path(paths.cavity), maps.cavity);
    const int detailDiffuse = w.texture(path(paths.detailDiffuse), maps.detailDiffuse);
    const int detailNormal = w.texture(path(paths.detailNormal), maps.detailNormal);
    for (auto [k, v] : {std::pair{"diffuse", diffuse}, {"specular", specular}, {"normal", normal}, {"cavity", cavity},
                        {"detail_diffuse", detailDiffuse}, {"detail_normal", detailNormal}})
        if (v >= 0) m.textures[k] = v;
    // Phong's exponent to a GGX roughness (Walter et al.: alpha^2 = 2 / (n + 2), roughness = sqrt(alpha)).
    const double roughness = std::sqrt(std::sqrt(2.0 / (double(glossiness) + 2.0)));
    json pbr{{"metallicFactor", 0.0}, {"roughnessFactor", std::clamp(roughness, 0.0, 1.0)}};
    if (diffuse >= 0) pbr["baseColorTexture"] = json{{"index", diffuse}};
    json mat{{"name", name}, {"pbrMetallicRoughness", pbr}};
    if (normal >= 0) mat["normalTexture"] = json{{"index", normal}};
    if (cavity >= 0) mat["occlusionTexture"] = json{{"index", cavity}};
    m.material = w.push("materials", std::move(mat));
    return m;
}

// A glTF node's rotation that turns -Z towards `forward` with +Y as near `up` as it can be.
glm::quat lookRotation(glm::vec3 forward, glm::vec3 up) {
    const glm::vec3 z = -unit(forward, glm::vec3(0.f, 0.f, -1.f));
    glm::vec3 x = glm::cross(up, z);
    if (glm::length(x) < 1e-6f) x = glm::cross(glm::vec3(0.f, 0.f, -1.f), z);
    x = glm::normalize(x);
    const glm::vec3 y = glm::cross(z, x);
    return glm::normalize(glm::quat_cast(glm::mat3(x, y, z)));
}

json quatJson(const glm::quat& q) { return json::array({double(q.x), double(q.y), double(q.z), double(q.w)}); }


}  // namespace


namespace {
Result<std::string> exportLevelImpl(const World& world, const LevelExportOptions& o, LevelExportStats* stats);
}  // namespace

// Whatever a library throws (memory, JSON) becomes an error, not an abort.
Result<std::string> exportLevel(const World& world, const LevelExportOptions& o, LevelExportStats* stats) {
    try {
        return exportLevelImpl(world, o, stats);
    } catch (const std::exception& e) {
        return makeError(std::string("cannot write the glTF: ") + e.what());
    }
}

namespace {
Result<std::string> exportLevelImpl(const World& world, const LevelExportOptions& o, LevelExportStats* stats) {
    const auto t0 = std::chrono::steady_clock::now();
    const Scene& scene = world.evaluated();
    const InstanceTable& table = world.table();
    const PropertyTable& params = depositProperties();
    Writer w;
    w.doc["asset"] = json{{"version", "2.0"}, {"generator", o.generator}};
    w.push("samplers", json{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}});
    LevelExportStats st;
    reportProgress(0.02f);

    // Assets: a material from the maps, then the mesh of every LOD.
    json assetsJson = json::array();
    std::vector<int> lod0(world.assetCount(), -1);
    for (size_t a = 0; a < world.assetCount(); ++a) {
        const AssetDesc& desc = scene.assets[a];
        const RockAsset& rock = world.rock(a);
        // An asset no rock draws is listed (indices stay the scene's) but not written.
        if (std::find(table.asset.begin(), table.asset.begin() + long(exportRockRows(table)), uint16_t(a)) == table.asset.begin() + long(exportRockRows(table))) {
            assetsJson.push_back(json{{"name", desc.name}, {"lods", json::array()}, {"radius", double(rock.radius)}, {"textures", json::object()}});
            continue;
        }
        const float gloss = world.presets().size() ? world.presets().presets().front().params.glossiness : DepositParams{}.glossiness;
        MaterialSet mat = writeMaterial(w, desc.name, desc.textures, scene, world.rockMaps(a), gloss);
        json lods = json::array();
        for (size_t l = 0; l < rock.lods.size(); ++l) {
            const int mesh = writeMesh(w, rock.lods[l], desc.name + " LOD" + std::to_string(l), mat.material);
            lods.push_back(mesh);
            ++st.meshes;
        }
        lod0[a] = lods.empty() ? -1 : lods[0].get<int>();
        // Each LOD's geometric error against LOD 0 over the radius: scree-render's pick (the
        // coarsest LOD whose error, projected, is within rock_error_pixels) and the page's.
        json lodErrors = json::array();
        for (size_t l = 0; l < rock.lods.size(); ++l)
            lodErrors.push_back(l < rock.lodErrors.size() ? double(rock.lodErrors[l] / std::max(rock.radius, 1e-9f)) : 0.0);
        assetsJson.push_back(json{{"name", desc.name}, {"lods", lods}, {"lod_errors", lodErrors}, {"rock_error_pixels", double(kRockErrorPixels)},
                                  {"material", mat.material}, {"radius", double(rock.radius)}, {"textures", mat.textures}});
        if (reportProgress(0.05f + 0.15f * float(a + 1) / float(world.assetCount()))) return makeError("cancelled");
    }

    // Presets: their parameters and deposit textures.
    json presetsJson = json::array();
    const std::vector<PresetImages>& presetMaps = world.presetMaps();
    for (size_t p = 0; p < world.presets().size(); ++p) {
        const DepositPreset& preset = world.presets().presets()[p];
        json pj{{"name", preset.name}, {"mapping", preset.mapping == DepositMapping::Triplanar ? "triplanar" : "uv"},
                {"params", allParamsJson(preset.params)}};
        if (p < presetMaps.size()) {
            // The preset's own files (DiffuseDeposit sRGB, SpecularDeposit, NormalDeposit); the
            // loaded maps split when a preset has none.
            const Image& ds = presetMaps[p].diffuseSpecular;
            Image rgb(ds.width, ds.height, 3), grey(ds.width, ds.height, 1);
            auto file = [&](const std::string& f) { return f.empty() ? std::string() : preset.resolve(f); };
            // The files when they are PNGs of the size the renderer uses (the page packs them into
            // one RGBA texture, as the renderer does); else the loaded maps, split.
            const bool split = exportPngSize(file(preset.textures.diffuse)) != glm::ivec2(ds.width, ds.height) ||
                               exportPngSize(file(preset.textures.specular)) != glm::ivec2(ds.width, ds.height);
            if (split && ds.channels >= 4)
                for (int y = 0; y < ds.height; ++y)
                    for (int x = 0; x < ds.width; ++x) {
                        for (int c = 0; c < 3; ++c) rgb.at(x, y)[c] = ds.at(x, y)[c];
                        grey.at(x, y)[0] = ds.at(x, y)[3];
                    }
            const int d = split ? w.texture("", rgb) : w.texture(file(preset.textures.diffuse), ds);
            const int sp = split ? w.texture("", grey) : w.texture(file(preset.textures.specular), ds);
            const int n = w.texture(file(preset.textures.normal), presetMaps[p].normal);
            if (d >= 0) pj["diffuse"] = d;
            if (sp >= 0) pj["specular"] = sp;
            if (n >= 0) pj["normal"] = n;
        }
        presetsJson.push_back(std::move(pj));
        if (progressCancelled()) return makeError("cancelled");
    }
    reportProgress(0.3f);

    json sceneNodes = json::array();
    json extras;

    // The terrain: chunks of terrainChunkQuads quads a side.
    const Heightfield* field = world.terrain();
    if (field && table.hasTerrain) {
        const SurfaceTextures& paths = scene.terrainTextures.diffuse.empty() ? scene.assets.front().textures : scene.terrainTextures;
        const size_t row = table.terrainRow();
        MaterialSet mat = writeMaterial(w, "terrain", paths, scene, world.terrainMaps(), table.deposit[row].glossiness);
        const int res = field->resolution(), q = std::clamp(o.terrainChunkQuads, 1, 254);  // 16-bit indices
        json children = json::array();
        std::map<std::pair<int, int>, int> sharedIndices;
        const int chunks = (res - 1 + q - 1) / q;
        for (int cj = 0; cj < chunks; ++cj)
            for (int ci = 0; ci < chunks; ++ci) {
                const int i0 = ci * q, j0 = cj * q, i1 = std::min(res - 1, i0 + q), j1 = std::min(res - 1, j0 + q);
                const std::string name = "terrain chunk " + std::to_string(ci) + "," + std::to_string(cj);
                const int mesh = writeTerrainChunk(w, *field, i0, j0, i1, j1, scene.terrain.textureTiling, name, mat.material, sharedIndices);
                children.push_back(w.push("nodes", json{{"name", name}, {"mesh", mesh}}));
                ++st.terrainChunks;
                ++st.meshes;
            }
        sceneNodes.push_back(w.push("nodes", json{{"name", "terrain"}, {"children", children}}));
        extras["terrain"] = json{{"size", double(field->size())}, {"resolution", res}, {"texture_tiling", double(scene.terrain.textureTiling)},
                                 {"material", mat.material}, {"preset", table.preset[row]}, {"deposit", allParamsJson(table.deposit[row])},
                                 {"textures", mat.textures}};
        if (reportProgress(0.45f)) return makeError("cancelled");
    }

    // The rocks: rows grouped by (layer, asset, cell); rows keep their table order within a group.
    const float size = field ? field->size() : scene.terrain.size;
    // At most 4096 cells a side (the cell index stays small whatever --cell-size asks).
    const float cell = std::max(o.cellSize > 0.f ? o.cellSize : std::max(16.f, size / 16.f), size / 4096.f);
    const size_t rows = table.hasTerrain ? table.size() - 1 : table.size();
    struct Key {
        int layer;  // -1: hand-placed
        int asset, cj, ci;
        auto operator<=>(const Key&) const = default;
    };
    std::map<Key, std::vector<uint32_t>> groups;
    for (size_t r = 0; r < rows; ++r) {
        int layer = -1;
        if (r >= table.placed)
            for (size_t l = 0; l + 1 < table.layerBegin.size(); ++l)
                if (r >= table.layerBegin[l] && r < table.layerBegin[l + 1]) layer = int(l);
        const glm::vec3 p(table.model[r][3]);
        const int ci = int(std::floor((p.x + size * 0.5f) / cell)), cj = int(std::floor((p.z + size * 0.5f) / cell));
        groups[Key{layer, int(table.asset[r]), cj, ci}].push_back(uint32_t(r));
    }
    size_t done = 0;
    std::vector<float> f;
    for (const auto& [key, members] : groups) {
        const size_t n = members.size();
        std::vector<float> T(n * 3), R(n * 4), S(n * 3);
        for (size_t k = 0; k < n; ++k) {
            glm::vec3 t, s;
            glm::quat q;
            exportDecompose(table.model[members[k]], t, q, s);
            std::memcpy(&T[k * 3], &t, 12);
            R[k * 4] = q.x, R[k * 4 + 1] = q.y, R[k * 4 + 2] = q.z, R[k * 4 + 3] = q.w;
            std::memcpy(&S[k * 3], &s, 12);
        }
        const size_t before = w.bin.size();
        json attrs{{"TRANSLATION", w.accessor(T.data(), n, kFloat, "VEC3")},
                   {"ROTATION", w.accessor(R.data(), n, kFloat, "VEC4")},
                   {"SCALE", w.accessor(S.data(), n, kFloat, "VEC3")}};
        json constants = json::object();
        // The preset: one for the node (its extras), or per rock an unsigned byte in a 4-byte
        // element (vertex attributes' alignment, which instance attributes follow).
        bool onePreset = true;
        for (size_t k = 1; k < n && onePreset; ++k) onePreset = table.preset[members[k]] == table.preset[members[0]];
        if (onePreset) {
            constants["preset"] = std::clamp(table.preset[members[0]], 0, 255);
        } else {
            std::vector<uint8_t> preset(n * 4, 0);
            for (size_t k = 0; k < n; ++k) preset[k * 4] = uint8_t(std::clamp(table.preset[members[k]], 0, 255));
            const int v = w.view(preset.data(), preset.size());
            w.doc["bufferViews"][size_t(v)]["byteStride"] = 4;
            attrs["_PRESET"] = w.push("accessors", json{{"bufferView", v}, {"componentType", kUByte}, {"count", n}, {"type", "SCALAR"}});
        }
        for (size_t i = 0; i < params.size(); ++i) {
            const std::string name = params.properties[i].name;
            float first[3], v[3];
            const int c = exportParamValues(i, table.deposit[members[0]], first);
            bool same = name != "coverage";
            for (size_t k = 1; k < n && same; ++k) {
                exportParamValues(i, table.deposit[members[k]], v);
                same = std::memcmp(first, v, sizeof(float) * size_t(c)) == 0;
            }
            if (same) {
                constants[name] = paramJson(i, table.deposit[members[0]]);
                continue;
            }
            f.resize(n * size_t(c));
            for (size_t k = 0; k < n; ++k) exportParamValues(i, table.deposit[members[k]], &f[k * size_t(c)]);
            attrs[depositAttributeName(name)] = w.accessor(f.data(), n, kFloat, c == 1 ? "SCALAR" : c == 2 ? "VEC2" : "VEC3");
        }
        st.instanceBytes += w.bin.size() - before;
        const std::string layerName = key.layer < 0 ? std::string("placed") : scene.layers[size_t(key.layer)].name;
        const std::string assetName = scene.assets[size_t(key.asset)].name;
        const std::string name = layerName + " " + assetName + " cell " + std::to_string(key.ci) + "," + std::to_string(key.cj);
        json node{{"name", name},
                  {"mesh", lod0[size_t(key.asset)]},
                  {"extensions", json{{"EXT_mesh_gpu_instancing", json{{"attributes", attrs}}}}},
                  {"extras", json{{"scree", json{{"layer", key.layer < 0 ? std::string() : layerName},
                                                 {"asset", key.asset},
                                                 {"cell", json::array({key.ci, key.cj})},
                                                 {"count", n},
                                                 {"deposit", constants}}}}}};
        sceneNodes.push_back(w.push("nodes", std::move(node)));
        st.instances += n;
        ++st.instancedNodes;
        ++done;
        if (reportProgress(0.45f + 0.45f * float(done) / float(groups.size()))) return makeError("cancelled");
    }

    // Cameras (glTF looks down -Z), the sun (KHR_lights_punctual: the light shines along -Z).
    json camerasJson = json::array();
    const float aspect = scene.render.height > 0 ? float(scene.render.width) / float(scene.render.height) : 16.f / 9.f;
    for (const Camera& c : scene.cameras) {
        const int cam = w.push("cameras", json{{"name", c.name},
                                                {"type", "perspective"},
                                                {"perspective", json{{"yfov", double(glm::radians(c.fov))},
                                                                     {"aspectRatio", double(aspect)},
                                                                     {"znear", double(c.nearPlane)},
                                                                     {"zfar", double(c.farPlane)}}}});
        const glm::quat q = lookRotation(c.target - c.position, glm::vec3(0.f, 1.f, 0.f));
        const int node = w.push("nodes", json{{"name", "camera " + c.name}, {"camera", cam}, {"translation", vec3Json(c.position)},
                                              {"rotation", quatJson(q)}});
        sceneNodes.push_back(node);
        camerasJson.push_back(json{{"name", c.name}, {"node", node}});
    }
    const glm::vec3 sunDir = unit(scene.sun.direction, glm::vec3(0.f, 1.f, 0.f));
    w.doc["extensions"]["KHR_lights_punctual"]["lights"] =
        json::array({json{{"name", "sun"}, {"type", "directional"}, {"color", vec3Json(scene.sun.color)}, {"intensity", double(scene.sun.intensity)}}});
    sceneNodes.push_back(w.push("nodes", json{{"name", "sun"}, {"rotation", quatJson(lookRotation(-sunDir, glm::vec3(0.f, 1.f, 0.f)))},
                                              {"extensions", json{{"KHR_lights_punctual", json{{"light", 0}}}}}}));

    // What each layer (and the terrain) would be drawn with under each preset: the web page's
    // "preset per layer" (the layer's chain resolved again with the preset replaced; the rocks'
    // own variation and overrides on top are not in it).
    auto bases = [&](const DepositOverride* block, bool terrain) {
        json out = json::array();
        for (const DepositPreset& preset : world.presets().presets()) {
            DepositOverride pick;  // names the preset, changes nothing else
            pick.preset = preset.name;
            out.push_back(allParamsJson(resolveDeposit(scene, world.presets(), {.block = block, .terrain = terrain, .own = &pick}).params));
        }
        return out;
    };
    json layersJson = json::array();
    for (const ScatterLayer& L : scene.layers) layersJson.push_back(json{{"name", L.name}, {"bases", bases(&L.deposit, false)}});
    layersJson.push_back(json{{"name", "placed"}, {"bases", bases(nullptr, false)}});
    extras["layers"] = layersJson;
    if (extras.contains("terrain")) extras["terrain"]["bases"] = bases(&scene.terrainDeposit, true);

    extras["format"] = "scree-level-export";
    extras["version"] = 1;
    extras["time"] = double(world.time());
    extras["sun"] = json{{"direction", vec3Json(sunDir)}, {"color", vec3Json(scene.sun.color)}, {"intensity", double(scene.sun.intensity)}};
    extras["sky"] = json{{"color", vec3Json(scene.sky.color)}, {"ground_color", vec3Json(scene.sky.groundColor)},
                         {"intensity", double(scene.sky.intensity)}, {"background", vec3Json(scene.sky.background)}};
    extras["render"] = json{{"width", scene.render.width}, {"height", scene.render.height}, {"exposure", double(scene.render.exposure)},
                            {"tonemap", scene.render.tonemap == Tonemap::Aces ? "aces" : "none"}};
    extras["presets"] = presetsJson;
    extras["assets"] = assetsJson;
    extras["cameras"] = camerasJson;
    w.doc["scenes"] = json::array({json{{"name", std::filesystem::path(scene.path).stem().string()}, {"nodes", sceneNodes},
                                        {"extras", json{{"scree", extras}}}}});
    w.doc["scene"] = 0;
    // Required when used: a client that does not know EXT_mesh_gpu_instancing would draw every
    // cell's rocks as one rock at the origin, which is wrong, not a fallback; one that does not know
    // KHR_mesh_quantization cannot read the byte normals.
    w.doc["extensionsUsed"] = json::array({"KHR_lights_punctual"});
    w.doc["extensionsRequired"] = json::array();
    for (auto [used, name] : {std::pair{st.instancedNodes > 0, "EXT_mesh_gpu_instancing"}, {!w.doc["meshes"].empty(), "KHR_mesh_quantization"}})
        if (used) {
            w.doc["extensionsUsed"].push_back(name);
            w.doc["extensionsRequired"].push_back(name);
        }
    if (w.doc["extensionsRequired"].empty()) w.doc.erase("extensionsRequired");
    for (const char* k : {"cameras", "textures", "images", "samplers", "materials", "meshes", "accessors", "bufferViews"})
        if (w.doc[k].empty()) w.doc.erase(k);
    if (!w.doc.contains("textures")) w.doc.erase("samplers");
    while (w.bin.size() % 4) w.bin.push_back('\0');
    st.images = w.doc.contains("images") ? w.doc["images"].size() : 0;
    if (progressCancelled()) return makeError("cancelled");

    std::string out;
    if (w.bin.size() > size_t(UINT32_MAX) - (size_t(64) << 20))
        return makeError("the level is too large for one glTF buffer (" + std::to_string(w.bin.size() >> 20) + " MiB; glTF's limit is 4 GiB): use a larger --cell-size or fewer rocks");
    // Names from the file system may not be UTF-8: such bytes become U+FFFD rather than an error.
    const auto dump = [&](int indent) { return w.doc.dump(indent, ' ', false, json::error_handler_t::replace); };
    if (w.bin.empty()) w.doc.erase("buffers");
    if (o.binary) {
        if (!w.bin.empty()) w.doc["buffers"] = json::array({json{{"byteLength", w.bin.size()}}});
        std::string text = dump(-1);
        while (text.size() % 4) text.push_back(' ');
        const uint32_t total = uint32_t(12 + 8 + text.size() + (w.bin.empty() ? 0 : 8 + w.bin.size()));
        out.reserve(total);
        auto u32 = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
        u32(0x46546C67u);  // "glTF"
        u32(2);
        u32(total);
        u32(uint32_t(text.size()));
        u32(0x4E4F534Au);  // "JSON"
        out += text;
        if (!w.bin.empty()) {
            u32(uint32_t(w.bin.size()));
            u32(0x004E4942u);  // "BIN\0"
            out += w.bin;
        }
    } else {
        static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string uri = "data:application/octet-stream;base64,";
        uri.reserve(uri.size() + (w.bin.size() + 2) / 3 * 4);
        for (size_t i = 0; i < w.bin.size(); i += 3) {
            const uint32_t a = uint8_t(w.bin[i]), b = i + 1 < w.bin.size() ? uint8_t(w.bin[i + 1]) : 0u,
                           c = i + 2 < w.bin.size() ? uint8_t(w.bin[i + 2]) : 0u;
            const uint32_t v = (a << 16) | (b << 8) | c;
            uri += b64[(v >> 18) & 63];
            uri += b64[(v >> 12) & 63];
            uri += i + 1 < w.bin.size() ? b64[(v >> 6) & 63] : '=';
            uri += i + 2 < w.bin.size() ? b64[v & 63] : '=';
        }
        if (!w.bin.empty()) w.doc["buffers"] = json::array({json{{"byteLength", w.bin.size()}, {"uri", std::move(uri)}}});
        out = dump(1);
    }
    reportProgress(1.f);
    st.bytes = out.size();
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = st;
    return out;
}

}  // namespace
}  // namespace scree
