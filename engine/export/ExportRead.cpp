// Reading an export back (export/LevelExport.h): our check of EXT_mesh_gpu_instancing and the
// rocks as a client reads them, through tinygltf.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "export/ExportCommon.h"
#include "export/LevelExport.h"

namespace scree {
namespace {

constexpr int kFloat = 5126, kUShort = 5123, kUInt = 5125, kUByte = 5121;


bool skipImages(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }

Result<tinygltf::Model> parseGltf(const std::string& bytes, const std::string& name) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skipImages, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool glb = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    const size_t first = bytes.find_first_not_of(" \t\r\n");
    if (!glb && (first == std::string::npos || bytes[first] != '{')) return makeError(name + ": not a glTF (neither a GLB nor JSON)");
    const bool ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                      unsigned(bytes.size()), "")
                        : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), "");
    if (!ok) {
        std::string e = err.empty() ? warn : err;
        std::replace(e.begin(), e.end(), '\n', ' ');
        return makeError(name + ": not a readable glTF (" + e + ")");
    }
    return model;
}

// Accessor `index` as floats (normalised integers scaled as glTF says), `comps` per element.
Result<std::vector<float>> readFloats(const tinygltf::Model& m, int index, int& comps, size_t& count) {
    if (index < 0 || size_t(index) >= m.accessors.size()) return makeError("accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = m.accessors[size_t(index)];
    comps = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    const int csize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (comps <= 0 || csize <= 0 || a.bufferView < 0 || size_t(a.bufferView) >= m.bufferViews.size())
        return makeError("accessor " + std::to_string(index) + " has no data");
    const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
    if (v.buffer < 0 || size_t(v.buffer) >= m.buffers.size()) return makeError("accessor " + std::to_string(index) + " has no buffer");
    const std::vector<unsigned char>& b = m.buffers[size_t(v.buffer)].data;
    const size_t stride = v.byteStride ? v.byteStride : size_t(comps * csize);
    count = a.count;
    const size_t begin = v.byteOffset + a.byteOffset;
    if (count && (begin + (count - 1) * stride + size_t(comps * csize) > v.byteOffset + v.byteLength || v.byteOffset + v.byteLength > b.size()))
        return makeError("accessor " + std::to_string(index) + " reads past its buffer");
    std::vector<float> out(count * size_t(comps));
    for (size_t i = 0; i < count; ++i)
        for (int c = 0; c < comps; ++c) {
            const unsigned char* p = b.data() + begin + i * stride + size_t(c * csize);
            float value = 0.f;
            switch (a.componentType) {
                case kFloat: std::memcpy(&value, p, 4); break;
                case kUByte: value = a.normalized ? float(*p) / 255.f : float(*p); break;
                case kUShort: {
                    uint16_t u;
                    std::memcpy(&u, p, 2);
                    value = a.normalized ? float(u) / 65535.f : float(u);
                    break;
                }
                case 5120: value = a.normalized ? std::max(float(int8_t(*p)) / 127.f, -1.f) : float(int8_t(*p)); break;
                case 5122: {
                    int16_t s;
                    std::memcpy(&s, p, 2);
                    value = a.normalized ? std::max(float(s) / 32767.f, -1.f) : float(s);
                    break;
                }
                case kUInt: {
                    uint32_t u;
                    std::memcpy(&u, p, 4);
                    value = float(u);
                    break;
                }
                default: return makeError("accessor " + std::to_string(index) + " has an unknown component type");
            }
            out[i * size_t(comps) + size_t(c)] = value;
        }
    return out;
}

std::vector<float> valueFloats(const tinygltf::Value& v) {
    std::vector<float> out;
    if (v.IsNumber() || v.IsInt()) out.push_back(float(v.GetNumberAsDouble()));
    else if (v.IsArray())
        for (size_t i = 0; i < v.ArrayLen(); ++i) out.push_back(float(v.Get(int(i)).GetNumberAsDouble()));
    return out;
}

Status readInstancing(const tinygltf::Model& m, const std::string& name, std::vector<ExportedInstance>* out, InstancingReport* report) {
    std::set<std::string> seen;
    for (size_t ni = 0; ni < m.nodes.size(); ++ni) {
        const tinygltf::Node& node = m.nodes[ni];
        auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
        if (ext == node.extensions.end()) continue;
        const std::string where = name + ": node " + std::to_string(ni) + " '" + node.name + "'";
        if (node.mesh < 0 || size_t(node.mesh) >= m.meshes.size()) return makeError(where + ": instanced, but has no mesh");
        const tinygltf::Value& attrs = ext->second.Get("attributes");
        if (!attrs.IsObject() || attrs.Keys().empty()) return makeError(where + ": EXT_mesh_gpu_instancing without attributes");
        size_t count = SIZE_MAX;
        std::map<std::string, std::vector<float>> data;
        std::map<std::string, int> comps;
        for (const std::string& key : attrs.Keys()) {
            const bool builtin = key == "TRANSLATION" || key == "ROTATION" || key == "SCALE";
            if (!builtin && key.rfind('_', 0) != 0) return makeError(where + ": attribute " + key + " is neither TRS nor custom (_NAME)");
            const int index = attrs.Get(key).GetNumberAsInt();
            int c = 0;
            size_t n = 0;
            Result<std::vector<float>> v = readFloats(m, index, c, n);
            if (!v) return makeError(where + ": " + key + ": " + v.error());
            const tinygltf::Accessor& a = m.accessors[size_t(index)];
            if ((key == "TRANSLATION" || key == "SCALE") && (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != kFloat))
                return makeError(where + ": " + key + " must be float VEC3");
            if (key == "ROTATION" && (a.type != TINYGLTF_TYPE_VEC4 || !(a.componentType == kFloat || (a.normalized && (a.componentType == 5120 || a.componentType == 5122)))))
                return makeError(where + ": ROTATION must be VEC4 of floats or of normalised signed bytes or shorts");
            if (count != SIZE_MAX && n != count)
                return makeError(where + ": " + key + " has " + std::to_string(n) + " elements, the others " + std::to_string(count));
            count = n;
            for (float x : *v)
                if (!std::isfinite(x)) return makeError(where + ": " + key + " has a value that is not finite");
            if (key == "ROTATION")
                for (size_t i = 0; i < n; ++i) {
                    const float* q = &(*v)[i * 4];
                    const float l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
                    if (std::abs(l - 1.f) > (a.componentType == kFloat ? 1e-5f : 2e-3f))
                        return makeError(where + ": ROTATION " + std::to_string(i) + " is not a unit quaternion (length " + std::to_string(l) + ")");
                }
            data[key] = std::move(*v);
            comps[key] = c;
            seen.insert(key);
        }
        if (count == 0) return makeError(where + ": no instances");
        // Scree's own layout: every deposit parameter once, as an attribute or in the extras.
        const tinygltf::Value& scree = node.extras.Get("scree");
        const tinygltf::Value& constants = scree.Get("deposit");
        std::vector<std::pair<std::string, const std::vector<float>*>> paramAttrs;
        std::vector<std::pair<std::string, std::vector<float>>> paramConsts;
        if (scree.IsObject()) {
            for (size_t i = 0; i < depositProperties().size(); ++i) {
                const std::string p = depositProperties().properties[i].name;
                const std::string attr = depositAttributeName(p);
                const bool isAttr = data.count(attr) > 0, isConst = constants.IsObject() && constants.Has(p);
                if (isAttr == isConst)
                    return makeError(where + ": deposit parameter " + p + (isAttr ? " is both an attribute and a constant" : " is missing"));
                const int want = exportComponentsOf(depositProperties().properties[i].type);
                if (isAttr && comps[attr] != want) return makeError(where + ": " + attr + " has " + std::to_string(comps[attr]) + " components, not " + std::to_string(want));
                if (isAttr) paramAttrs.push_back({p, &data[attr]});
                else {
                    std::vector<float> v = valueFloats(constants.Get(p));
                    if (int(v.size()) != want) return makeError(where + ": extras deposit " + p + " has " + std::to_string(v.size()) + " values, not " + std::to_string(want));
                    paramConsts.push_back({p, std::move(v)});
                }
            }
            if (!data.count("_PRESET") && !(constants.IsObject() && constants.Has("preset")))
                return makeError(where + ": the preset is neither an attribute (_PRESET) nor in the extras");
        }
        if (report) {
            ++report->nodes;
            report->instances += count;
        }
        if (out) {
            const std::vector<float> one{1.f, 1.f, 1.f}, zero{0.f, 0.f, 0.f}, idq{0.f, 0.f, 0.f, 1.f};
            for (size_t i = 0; i < count; ++i) {
                ExportedInstance e;
                e.node = int(ni);
                const std::vector<float>& t = data.count("TRANSLATION") ? data["TRANSLATION"] : zero;
                const std::vector<float>& r = data.count("ROTATION") ? data["ROTATION"] : idq;
                const std::vector<float>& s = data.count("SCALE") ? data["SCALE"] : one;
                const size_t ti = data.count("TRANSLATION") ? i : 0, ri = data.count("ROTATION") ? i : 0, si = data.count("SCALE") ? i : 0;
                for (int c = 0; c < 3; ++c) e.translation[c] = t[ti * 3 + size_t(c)], e.scale[c] = s[si * 3 + size_t(c)];
                for (int c = 0; c < 4; ++c) e.rotation[c] = r[ri * 4 + size_t(c)];
                for (auto& [p, v] : paramAttrs) {
                    const size_t c = v->size() / count;
                    e.params.push_back({p, std::vector<float>(v->begin() + long(i * c), v->begin() + long((i + 1) * c))});
                }
                for (auto& [p, v] : paramConsts) e.params.push_back({p, v});
                if (data.count("_PRESET")) e.params.push_back({"preset", {data["_PRESET"][i]}});
                else if (constants.IsObject() && constants.Has("preset")) e.params.push_back({"preset", valueFloats(constants.Get("preset"))});
                out->push_back(std::move(e));
            }
        }
    }
    if (report) report->attributes.assign(seen.begin(), seen.end());
    return okStatus();
}

}  // namespace

Result<InstancingReport> checkLevelGltf(const std::string& bytes, const std::string& name) {
    Result<tinygltf::Model> m = parseGltf(bytes, name);
    if (!m) return makeError(m.error());
    InstancingReport r;
    if (Status s = readInstancing(*m, name, nullptr, &r); !s) return makeError(s.error());
    // A Scree export of a level without rocks has none; anything else without one is not ours.
    const bool scree = !m->scenes.empty() && m->scenes[0].extras.Get("scree").IsObject();
    if (r.nodes == 0 && !scree) return makeError(name + ": no node uses EXT_mesh_gpu_instancing (and it is not a Scree level export)");
    return r;
}

Result<std::vector<ExportedInstance>> readExportedInstances(const std::string& bytes, const std::string& name) {
    Result<tinygltf::Model> m = parseGltf(bytes, name);
    if (!m) return makeError(m.error());
    std::vector<ExportedInstance> out;
    if (Status s = readInstancing(*m, name, &out, nullptr); !s) return makeError(s.error());
    return out;
}

}  // namespace scree
