// [SECTION] index: URI policy · Accessors · Nodes and primitives · Entry points
#include "asset/GltfImport.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <map>
#include <optional>
#include <unordered_map>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "core/FileIO.h"

namespace scree {
namespace {
namespace fs = std::filesystem;

// [SECTION] URI policy
std::string percentDecode(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(uint8_t(s[i + 1])) && std::isxdigit(uint8_t(s[i + 2]))) {
            out += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

// "" when the URI may be read; else why not.
std::string uriProblem(const std::string& raw) {
    if (raw.rfind("data:", 0) == 0) return {};
    const std::string uri = percentDecode(raw);
    if (uri.empty()) return "is empty";
    if (uri.find('\0') != std::string::npos) return "holds a NUL byte";
    const size_t colon = uri.find(':'), slash = uri.find_first_of("/\\");
    if (colon != std::string::npos && (slash == std::string::npos || colon < slash)) return "points to a network or another scheme";
    if (uri[0] == '/' || uri[0] == '\\') return "is an absolute path";
    for (const auto& part : fs::path(uri)) {
        const std::string p = part.string();
        if (p == ".." ) return "leaves the file's folder";
    }
    if (uri.find("\\..") != std::string::npos || uri.rfind("..\\", 0) == 0) return "leaves the file's folder";
    return {};
}

// The JSON's URIs, checked before tinygltf sees the file.
std::string checkUris(const std::string& json, const std::string& name) {
    nlohmann::json j = nlohmann::json::parse(json, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return name + ": not a glTF file (its JSON does not parse)";
    // glTF 1.0 (a different schema: meshes by id, techniques) is not read.
    if (auto a = j.find("asset"); a != j.end() && a->is_object())
        if (auto v = a->find("version"); v != a->end() && v->is_string() && !v->get<std::string>().empty() && v->get<std::string>()[0] == '1')
            return name + ": glTF " + v->get<std::string>() + " (only glTF 2.0 is read: convert it, e.g. with gltf-pipeline)";
    // glTF 1.0 as other exporters wrote it: a version number, or no asset block; its meshes are
    // named by id (an object, not an array).
    const auto a = j.find("asset");
    const bool v1Number = a != j.end() && a->is_object() && a->contains("version") && (*a)["version"].is_number() && (*a)["version"].get<double>() < 2.0;
    if (auto m = j.find("meshes"); v1Number || (m != j.end() && m->is_object()))
        return name + ": glTF 1.0 (only glTF 2.0 is read: convert it, e.g. with gltf-pipeline)";
    // Extensions that change how geometry is stored cannot be read without their decoder; found
    // here, before tinygltf trips over the accessors they leave without buffer views.
    if (auto req = j.find("extensionsRequired"); req != j.end() && req->is_array())
        for (const nlohmann::json& e : *req)
            if (e.is_string() && (e == "KHR_draco_mesh_compression" || e == "EXT_meshopt_compression"))
                return name + ": requires the extension " + e.get<std::string>() + ", which Scree does not read (export without compression)";
    for (const char* kind : {"buffers", "images"}) {
        auto it = j.find(kind);
        if (it == j.end() || !it->is_array()) continue;
        for (size_t i = 0; i < it->size(); ++i) {
            const nlohmann::json& e = (*it)[i];
            if (!e.is_object() || !e.contains("uri")) continue;
            if (!e["uri"].is_string()) return name + ": " + kind + "[" + std::to_string(i) + "].uri is not a string";
            const std::string uri = e["uri"].get<std::string>();
            if (std::string why = uriProblem(uri); !why.empty())
                return name + ": " + kind + "[" + std::to_string(i) + "].uri '" + uri.substr(0, 64) + "' " + why + " (refused)";
        }
    }
    return {};
}

struct FsContext {
    fs::path folder;  // canonical; empty: no external files
    std::string error;
};

bool fsExists(const std::string& path, void* user) {
    auto* c = static_cast<FsContext*>(user);
    std::error_code ec;
    return !c->folder.empty() && fs::is_regular_file(path, ec);
}
std::string fsExpand(const std::string& path, void*) { return path; }  // no ~ or $VAR expansion, ever
bool fsRead(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto* c = static_cast<FsContext*>(user);
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(path, ec);
    const std::string folder = c->folder.string() + "/";
    if (c->folder.empty() || ec || p.string().rfind(folder, 0) != 0) {
        c->error = path + " is outside the glTF file's folder (refused)";
        if (err) *err = c->error;
        return false;
    }
    const auto size = fs::file_size(p, ec);
    if (ec || size > kMaxGltfFileBytes) {
        c->error = path + (ec ? ": cannot read" : ": larger than the limit of " + std::to_string(kMaxGltfFileBytes >> 20) + " MiB");
        if (err) *err = c->error;
        return false;
    }
    std::ifstream in(p, std::ios::binary);
    out->resize(size_t(size));
    if (size && !in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
        if (err) *err = path + ": cannot read";
        return false;
    }
    return true;
}
bool fsWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err = "writing is not allowed while reading";
    return false;
}
bool noImageDecode(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }

// [SECTION] Accessors
size_t componentBytes(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

// A checked view of one accessor: every element lies inside its buffer.
struct View {
    const uint8_t* base = nullptr;
    size_t count = 0, stride = 0, components = 0;
    int type = 0;
    bool normalized = false;
    double component(size_t i, size_t c) const {
        const uint8_t* p = base + i * stride + c * componentBytes(type);
        switch (type) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
            case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : v; }
            case TINYGLTF_COMPONENT_TYPE_BYTE: return normalized ? std::max(int8_t(p[0]) / 127.0, -1.0) : int8_t(p[0]);
            default: return 0.0;
        }
    }
};

Result<View> accessorView(const tinygltf::Model& m, int index, const std::string& what, size_t components, const std::vector<int>& types) {
    const std::string where = what + " (accessor " + std::to_string(index) + ")";
    if (index < 0 || size_t(index) >= m.accessors.size()) return makeError(where + " does not exist");
    const tinygltf::Accessor& a = m.accessors[size_t(index)];
    if (a.sparse.isSparse) return makeError(where + " is sparse (not read)");
    if (std::find(types.begin(), types.end(), a.componentType) == types.end())
        return makeError(where + " has component type " + std::to_string(a.componentType) + ", not one Scree reads here");
    if (size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type))) != components)
        return makeError(where + " has " + std::to_string(tinygltf::GetNumComponentsInType(uint32_t(a.type))) + " components, not " + std::to_string(components));
    if (a.bufferView < 0 || size_t(a.bufferView) >= m.bufferViews.size()) return makeError(where + " has no buffer view");
    const tinygltf::BufferView& bv = m.bufferViews[size_t(a.bufferView)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= m.buffers.size()) return makeError(where + ": its buffer view names no buffer");
    const std::vector<unsigned char>& data = m.buffers[size_t(bv.buffer)].data;
    const size_t elem = componentBytes(a.componentType) * components;
    const size_t stride = bv.byteStride ? bv.byteStride : elem;
    if (stride < elem || stride > 252) return makeError(where + ": byte stride " + std::to_string(bv.byteStride) + " is invalid");
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
        return makeError(where + ": its buffer view runs past the end of its buffer");
    if (a.count == 0) return makeError(where + " is empty");
    if (a.byteOffset > bv.byteLength || a.count > (bv.byteLength - a.byteOffset) / stride + 1 ||
        a.byteOffset + (a.count - 1) * stride + elem > bv.byteLength)
        return makeError(where + ": " + std::to_string(a.count) + " elements run past the end of its buffer view");
    View v;
    v.base = data.data() + bv.byteOffset + a.byteOffset;
    v.count = a.count;
    v.stride = stride;
    v.components = components;
    v.type = a.componentType;
    v.normalized = a.normalized;
    return v;
}

// [SECTION] Nodes and primitives
glm::dmat4 localMatrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());  // column-major, as glTF
    glm::dmat4 m(1.0);
    if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4) m *= glm::mat4_cast(glm::normalize(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2])));
    if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
}

struct Builder {
    PolyMesh mesh;
    std::map<std::array<uint32_t, 3>, int> weld;  // bit patterns of a position -> its vertex
    size_t triangles = 0;
    size_t skippedPrimitives = 0;  // points and lines
    bool anyUv = false;
    int vertexOf(const glm::vec3& p) {
        std::array<uint32_t, 3> key;
        std::memcpy(key.data(), &p, 12);
        auto [it, fresh] = weld.emplace(key, int(mesh.positions.size()));
        if (fresh) mesh.positions.push_back(p);
        return it->second;
    }
};

Status addPrimitive(const tinygltf::Model& m, const tinygltf::Primitive& prim, const glm::dmat4& xf, const std::string& meshName,
                    Builder& b, ImportReport& rep) {
    const std::string what = "mesh '" + meshName + "'";
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP && prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        rep.note("points and lines ignored");
        ++b.skippedPrimitives;
        return okStatus();
    }
    if (!prim.targets.empty()) rep.note("morph targets ignored (the base shape is used)");
    auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) return makeError(what + ": a primitive has no POSITION");
    // KHR_mesh_quantization allows integer positions (normalised or not) and texture coordinates;
    // the node's transform carries the scale back.
    const std::vector<int> anyType = {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                      TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
    const bool quantized = std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), "KHR_mesh_quantization") != m.extensionsUsed.end();
    Result<View> pv = accessorView(m, pos->second, what + " POSITION", 3, quantized ? anyType : std::vector<int>{TINYGLTF_COMPONENT_TYPE_FLOAT});
    if (!pv) return pv.takeError();
    std::optional<View> tv;
    if (auto t = prim.attributes.find("TEXCOORD_0"); t != prim.attributes.end()) {
        Result<View> r = accessorView(m, t->second, what + " TEXCOORD_0", 2,
                                      quantized ? anyType
                                                : std::vector<int>{TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
        if (!r) return r.takeError();
        if (r->count != pv->count) return makeError(what + ": TEXCOORD_0 has " + std::to_string(r->count) + " elements, POSITION " + std::to_string(pv->count));
        tv = *r;
    }
    if (prim.attributes.count("COLOR_0")) rep.note("vertex colours ignored");
    if (prim.material >= 0) rep.note("materials ignored (Scree's textures come from the asset's own maps and bakes)");
    // Corner list: the indices, or 0..count-1.
    std::vector<uint32_t> idx;
    if (prim.indices >= 0) {
        Result<View> iv = accessorView(m, prim.indices, what + " indices", 1,
                                       {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
        if (!iv) return iv.takeError();
        idx.resize(iv->count);
        for (size_t i = 0; i < iv->count; ++i) {
            double v = iv->component(i, 0);
            if (v >= double(pv->count)) return makeError(what + ": index " + std::to_string(uint64_t(v)) + " is past its " + std::to_string(pv->count) + " vertices");
            idx[i] = uint32_t(v);
        }
    } else {
        idx.resize(pv->count);
        for (size_t i = 0; i < idx.size(); ++i) idx[i] = uint32_t(i);
    }
    std::vector<std::array<uint32_t, 3>> tris;
    if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
        if (idx.size() % 3) {  // invalid by the specification; what tools do: drop the rest
            rep.note(what + ": " + std::to_string(idx.size()) + " triangle corners is not a multiple of 3 (the last " +
                     std::to_string(idx.size() % 3) + " dropped)");
            idx.resize(idx.size() - idx.size() % 3);
        }
        for (size_t i = 0; i + 2 < idx.size(); i += 3) tris.push_back({idx[i], idx[i + 1], idx[i + 2]});
    } else if (prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 0; i + 2 < idx.size(); ++i) tris.push_back(i % 2 ? std::array{idx[i + 1], idx[i], idx[i + 2]} : std::array{idx[i], idx[i + 1], idx[i + 2]});
    } else {
        for (size_t i = 1; i + 1 < idx.size(); ++i) tris.push_back({idx[0], idx[i], idx[i + 1]});
    }
    if (b.triangles + tris.size() > kMaxGltfTriangles) return makeError("more than " + std::to_string(kMaxGltfTriangles) + " triangles");
    b.triangles += tris.size();
    const bool mirrored = glm::determinant(glm::dmat3(xf)) < 0.0;
    std::vector<int> vert(pv->count, -1);
    auto vertexAt = [&](uint32_t i) -> Result<int> {
        if (vert[i] >= 0) return vert[i];
        glm::dvec4 p = xf * glm::dvec4(pv->component(i, 0), pv->component(i, 1), pv->component(i, 2), 1.0);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || std::fabs(p.x) > 1e6 || std::fabs(p.y) > 1e6 || std::fabs(p.z) > 1e6)
            return makeError(what + ": vertex " + std::to_string(i) + " is not a finite position within +-1e6 (after its node's transform)");
        return vert[i] = b.vertexOf(glm::vec3(p));
    };
    for (auto t : tris) {
        if (mirrored) std::swap(t[1], t[2]);
        int v[3];
        for (int k = 0; k < 3; ++k) {
            Result<int> r = vertexAt(t[size_t(k)]);
            if (!r) return r.takeError();
            v[k] = *r;
        }
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
            rep.note("degenerate triangles dropped");
            continue;
        }
        b.mesh.faceSizes.push_back(3);
        for (int k = 0; k < 3; ++k) {
            b.mesh.faceIndices.push_back(v[k]);
            if (tv) {
                const uint32_t i = t[size_t(k)];
                glm::vec2 uv(float(tv->component(i, 0)), 1.f - float(tv->component(i, 1)));
                if (!std::isfinite(uv.x) || !std::isfinite(uv.y) || std::fabs(uv.x) > 1e6f || std::fabs(uv.y) > 1e6f)
                    return makeError(what + ": texture coordinate " + std::to_string(i) + " is not finite within +-1e6");
                b.mesh.faceUvIndices.push_back(int(b.mesh.uvs.size()));
                b.mesh.uvs.push_back(uv);
                b.anyUv = true;
            } else {
                b.mesh.faceUvIndices.push_back(-1);
            }
        }
    }
    return okStatus();
}

// Welds vertices closer than `eps` (exporters and our own smoothing can give a vertex that two
// primitives or patches share positions a few bits apart): cells of size eps, the 27 around each.
// Faces left with a repeated corner are dropped.
size_t weldByDistance(PolyMesh& m, float eps) {
    if (!(eps > 0.f)) return 0;
    auto cellOf = [&](const glm::vec3& p) { return glm::ivec3(glm::floor(p / eps)); };
    struct CellHash {
        size_t operator()(const glm::ivec3& c) const { return size_t(c.x) * 73856093u ^ size_t(c.y) * 19349663u ^ size_t(c.z) * 83492791u; }
    };
    std::unordered_map<glm::ivec3, std::vector<int>, CellHash> grid;
    std::vector<int> remap(m.positions.size());
    std::vector<glm::vec3> kept;
    size_t merged = 0;
    for (size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3 p = m.positions[i];
        const glm::ivec3 c = cellOf(p);
        int found = -1;
        for (int dz = -1; dz <= 1 && found < 0; ++dz)
            for (int dy = -1; dy <= 1 && found < 0; ++dy)
                for (int dx = -1; dx <= 1 && found < 0; ++dx) {
                    auto it = grid.find(c + glm::ivec3(dx, dy, dz));
                    if (it == grid.end()) continue;
                    for (int k : it->second)
                        if (glm::length(kept[size_t(k)] - p) <= eps) {
                            found = k;
                            break;
                        }
                }
        if (found < 0) {
            found = int(kept.size());
            kept.push_back(p);
            grid[c].push_back(found);
        } else {
            ++merged;
        }
        remap[i] = found;
    }
    if (!merged) return 0;
    m.positions = std::move(kept);
    PolyMesh out;
    out.positions = std::move(m.positions);
    out.uvs = std::move(m.uvs);
    size_t off = 0;
    for (int n : m.faceSizes) {
        int v[3];
        for (int k = 0; k < 3; ++k) v[k] = remap[size_t(m.faceIndices[off + size_t(k)])];
        if (v[0] != v[1] && v[1] != v[2] && v[0] != v[2]) {
            out.faceSizes.push_back(n);
            for (int k = 0; k < 3; ++k) {
                out.faceIndices.push_back(v[k]);
                out.faceUvIndices.push_back(m.faceUvIndices[off + size_t(k)]);
            }
        }
        off += size_t(n);
    }
    m = std::move(out);
    return merged;
}

// Shares identical (vertex, uv) corners' UV values so the subdivision sees continuous charts.
void shareUvs(PolyMesh& m) {
    std::map<std::pair<int, std::array<uint32_t, 2>>, int> seen;
    std::vector<glm::vec2> uvs;
    for (size_t k = 0; k < m.faceUvIndices.size(); ++k) {
        int& i = m.faceUvIndices[k];
        if (i < 0) continue;
        std::array<uint32_t, 2> bits;
        std::memcpy(bits.data(), &m.uvs[size_t(i)], 8);
        auto [it, fresh] = seen.emplace(std::make_pair(m.faceIndices[k], bits), int(uvs.size()));
        if (fresh) uvs.push_back(m.uvs[size_t(i)]);
        i = it->second;
    }
    m.uvs = std::move(uvs);
}

}  // namespace

// [SECTION] Entry points
Result<PolyMesh> parseGltf(const std::string& bytes, const std::string& name, const std::string& folder, const MeshImportOptions& options,
                           ImportReport* report) {
    ImportReport localReport;
    ImportReport& rep = report ? *report : localReport;
    if (bytes.empty()) return makeError(name + ": file is empty");
    if (bytes.size() > kMaxGltfFileBytes) return makeError(name + ": larger than the limit of " + std::to_string(kMaxGltfFileBytes >> 20) + " MiB");
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    // The JSON, for the URI check: the whole text, or a GLB's first chunk (header checked here).
    std::string json;
    if (binary) {
        uint32_t header[5];
        if (bytes.size() < 20) return makeError(name + ": GLB header is truncated");
        std::memcpy(header, bytes.data(), 20);
        if (header[1] != 2) return makeError(name + ": GLB version " + std::to_string(header[1]) + " (only glTF 2.0 is read)");
        if (header[2] != bytes.size()) return makeError(name + ": GLB length field says " + std::to_string(header[2]) + " bytes, the file has " + std::to_string(bytes.size()));
        if (header[4] != 0x4E4F534Au || header[3] > bytes.size() - 20) return makeError(name + ": GLB's first chunk is not a JSON chunk inside the file");
        json.assign(bytes.data() + 20, header[3]);
    } else {
        json = bytes;
    }
    if (std::string e = checkUris(json, name); !e.empty()) return makeError(e);

    FsContext ctx;
    if (!folder.empty()) {
        std::error_code ec;
        ctx.folder = fs::weakly_canonical(fs::absolute(folder, ec), ec);
        if (ec) ctx.folder.clear();
    }
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&fsExists, &fsExpand, &fsRead, &fsWrite, &ctx});
    loader.SetImageLoader(&noImageDecode, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const std::string base = ctx.folder.string();
    bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()), unsigned(bytes.size()), base)
                     : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), base);
    if (!ok) {
        std::string e = !ctx.error.empty() ? ctx.error : err;
        for (char& c : e)
            if (c == '\n' || c == '\r') c = ' ';
        while (!e.empty() && e.back() == ' ') e.pop_back();
        return makeError(name + ": " + (e.empty() ? "cannot read the glTF" : e.substr(0, 200)));
    }
    for (const tinygltf::Buffer& buf : model.buffers)
        if (buf.data.empty()) return makeError(name + ": a buffer is empty or could not be read");
    // Extensions that change how geometry is stored cannot be read without their decoder; others
    // (materials, lights, texture transforms) do not touch a rock's shape.
    for (const std::string& ext : model.extensionsRequired) {
        if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression")
            return makeError(name + ": requires the extension " + ext + ", which Scree does not read (export without compression)");
        if (ext != "KHR_mesh_quantization") rep.note("extension " + ext + " ignored");  // quantized attributes are read
    }

    for (const tinygltf::Mesh& me : model.meshes) rep.objects.push_back(me.name);
    for (const tinygltf::Node& n : model.nodes)
        if (n.mesh >= 0 && !n.name.empty() && std::find(rep.objects.begin(), rep.objects.end(), n.name) == rep.objects.end()) rep.objects.push_back(n.name);

    // Walk the scene (the default one, else the first, else every root node) with transforms.
    Builder b;
    bool found = options.object.empty();
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        int s = model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? model.defaultScene : 0;
        roots = model.scenes[size_t(s)].nodes;
    } else {
        std::vector<uint8_t> child(model.nodes.size(), 0);
        for (const tinygltf::Node& n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = 1;
        for (size_t i = 0; i < model.nodes.size(); ++i)
            if (!child[i]) roots.push_back(int(i));
    }
    std::vector<uint8_t> visiting(model.nodes.size(), 0);
    std::function<Status(int, const glm::dmat4&, int)> visit = [&](int ni, const glm::dmat4& parent, int depth) -> Status {
        if (ni < 0 || size_t(ni) >= model.nodes.size()) return makeError(name + ": node " + std::to_string(ni) + " does not exist");
        if (visiting[size_t(ni)] || depth > 64) return makeError(name + ": node " + std::to_string(ni) + " is its own ancestor (a cycle)");
        visiting[size_t(ni)] = 1;
        const tinygltf::Node& n = model.nodes[size_t(ni)];
        const glm::dmat4 xf = parent * localMatrix(n);
        if (n.mesh >= 0) {
            if (size_t(n.mesh) >= model.meshes.size()) return makeError(name + ": node '" + n.name + "' names mesh " + std::to_string(n.mesh) + ", which does not exist");
            const tinygltf::Mesh& me = model.meshes[size_t(n.mesh)];
            if (options.object.empty() || me.name == options.object || n.name == options.object) {
                found = true;
                for (const tinygltf::Primitive& p : me.primitives)
                    if (Status s = addPrimitive(model, p, xf, me.name.empty() ? std::to_string(n.mesh) : me.name, b, rep); !s)
                        return makeError(name + ": " + s.error());
            }
        }
        if (n.skin >= 0) rep.note("skins ignored (the bind pose is used)");
        for (int c : n.children)
            if (Status s = visit(c, xf, depth + 1); !s) return s;
        visiting[size_t(ni)] = 0;
        return okStatus();
    };
    for (int r : roots)
        if (Status s = visit(r, glm::dmat4(1.0), 0); !s) return s.takeError();
    // A file with meshes and no node that places them (a library of meshes, no scene): every
    // mesh at the origin, as glTF viewers show it.
    if (b.mesh.faceSizes.empty() && !model.meshes.empty() &&
        std::none_of(model.nodes.begin(), model.nodes.end(), [](const tinygltf::Node& n) { return n.mesh >= 0; })) {
        rep.note("no node places a mesh: every mesh read at the origin");
        for (size_t mi = 0; mi < model.meshes.size(); ++mi) {
            const tinygltf::Mesh& me = model.meshes[mi];
            if (!options.object.empty() && me.name != options.object) continue;
            found = true;
            for (const tinygltf::Primitive& p : me.primitives)
                if (Status s = addPrimitive(model, p, glm::dmat4(1.0), me.name.empty() ? std::to_string(mi) : me.name, b, rep); !s)
                    return makeError(name + ": " + s.error());
        }
    }
    if (!model.animations.empty()) rep.note("animations ignored");
    if (!found) {
        std::string list;
        for (const std::string& o : rep.objects) list += (list.empty() ? "" : ", ") + (o.empty() ? std::string("(unnamed)") : o);
        return makeError(name + ": no mesh or node named '" + options.object + "'" + (list.empty() ? "" : " (it has: " + list + ")"));
    }
    if (b.mesh.faceSizes.empty())
        return makeError(name + ": no triangles" + (options.object.empty() ? "" : " in '" + options.object + "'") +
                         (b.skippedPrimitives ? " (its primitives are points or lines)" : model.meshes.empty() ? " (it has no meshes)" : ""));
    {
        glm::vec3 lo = b.mesh.positions[0], hi = lo;
        for (const glm::vec3& p : b.mesh.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        if (b.mesh.faceUvIndices.empty()) b.mesh.faceUvIndices.assign(b.mesh.faceIndices.size(), -1);
        weldByDistance(b.mesh, 1e-6f * glm::length(hi - lo));
        if (b.mesh.faceSizes.empty()) return makeError(name + ": every triangle is degenerate");
    }
    if (!b.anyUv) {
        b.mesh.uvs.clear();
        b.mesh.faceUvIndices.clear();
    } else {
        size_t without = 0;
        for (size_t f = 0; f < b.mesh.faceSizes.size(); ++f) without += b.mesh.faceUvIndices[3 * f] < 0;
        if (without) rep.note(std::to_string(without) + " of " + std::to_string(b.mesh.faceSizes.size()) + " faces have no texture coordinates");
        shareUvs(b.mesh);
    }
    return std::move(b.mesh);
}

Result<PolyMesh> readGltf(const std::string& path, const MeshImportOptions& options, ImportReport* report) {
    Result<std::string> bytes = readTextFile(path, kMaxGltfFileBytes);
    if (!bytes) return bytes.takeError();
    return parseGltf(*bytes, path, fs::path(path).parent_path().empty() ? "." : fs::path(path).parent_path().string(), options, report);
}

}  // namespace scree
