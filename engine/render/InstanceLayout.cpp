#include "render/InstanceLayout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/packing.hpp>
#include <glm/trigonometric.hpp>

#include "world/World.h"

namespace scree::gpu {

namespace {
uint64_t paramBit(const char* name) { return 1ull << depositProperties().indexOf(name); }

// "shadow_width" -> "shadowWidth"
std::string camel(const char* name) {
    std::string out;
    bool up = false;
    for (const char* c = name; *c; ++c) {
        if (*c == '_') {
            up = true;
            continue;
        }
        out += up ? char(std::toupper(static_cast<unsigned char>(*c))) : *c;
        up = false;
    }
    return out;
}

int componentsOf(PropType t) {
    switch (t) {
        case PropType::Vec2:
        case PropType::Range: return 2;
        case PropType::Vec3:
        case PropType::Color:
        case PropType::Direction:
        case PropType::ScalarOrVec3: return 3;
        default: return 1;
    }
}

// [SECTION] The derived values: what the shader reads that is not a parameter as it is.
void depositXform(const InstanceColumns& in, float* o) {
    // DepositTiling times (cos, sin) of the texture's rotation, then (cos, sin): the UV transform.
    const float a = glm::radians(in.params.textureRotation);
    o[0] = in.params.depositTiling * std::cos(a);
    o[1] = in.params.depositTiling * std::sin(a);
    o[2] = std::cos(a);
    o[3] = std::sin(a);
}
void presetLayer(const InstanceColumns& in, float* o) { o[0] = float(in.preset); }
void mapping(const InstanceColumns& in, float* o) { o[0] = in.mapping == DepositMapping::Triplanar ? 1.f : 0.f; }
void packedColor(const InstanceColumns& in, float* o) {
    const glm::vec3 c = in.params.depositColor * in.packedColor;
    o[0] = c.x, o[1] = c.y, o[2] = c.z;
}
void shelterMap(const InstanceColumns& in, float* o) { o[0] = float(in.shelterMap); }

}  // namespace

std::string GpuField::glslType() const {
    static const char* t[] = {"float", "float", "vec2", "vec3", "vec4"};
    return t[components];
}

const InstanceLayout& instanceLayout() {
    static const InstanceLayout layout = [] {
        InstanceLayout L;
        // Every parameter the shader reads as it is, in the table's order...
        const PropertyTable& t = depositProperties();
        for (size_t i = 0; i < t.size(); ++i) {
            const Property& p = t.properties[i];
            if (!(p.flags & prop::kGpu)) continue;
            L.mFields.push_back({camel(p.name), componentsOf(p.type), 0, 0, !(p.flags & prop::kGpuFloat), int(i), 1ull << i, nullptr, p.help});
        }
        // ... then what is derived from the parameters and the preset.
        L.mFields.push_back({"depositXform", 4, 0, 0, false, -1, paramBit("deposit_tiling") | paramBit("texture_rotation"), depositXform,
                             "DepositTiling x (cos, sin) of the texture rotation, then (cos, sin)"});
        L.mFields.push_back({"presetLayer", 1, 0, 0, true, -1, rowfield::kPreset, presetLayer, "the preset's layer in the deposit texture arrays"});
        L.mFields.push_back({"mapping", 1, 0, 0, true, -1, rowfield::kPreset, mapping, "0 UV, 1 world-space triplanar (the preset's)"});
        L.mFields.push_back({"packedColor", 3, 0, 0, true, -1, paramBit("deposit_color") | rowfield::kPreset, packedColor,
                             "colourises the grey deposit of the merged form: deposit_color x the preset's colour"});
        L.mFields.push_back({"shelterMap", 1, 0, 0, true, -1, rowfield::kShelter, shelterMap, "the shelter map of the row's direction (-1: none)"});
        // First fit, in order, into groups of four components of the field's kind (float or half).
        std::vector<int> used;
        std::vector<bool> half;
        for (GpuField& f : L.mFields) {
            size_t g = 0;
            while (g < used.size() && (half[g] != f.half || used[g] + f.components > 4)) ++g;
            if (g == used.size()) used.push_back(0), half.push_back(f.half);
            f.group = int(g);
            f.offset = used[g];
            used[g] += f.components;
        }
        L.mGroups = int(used.size());
        // The columns after the transform's: a float group each, and a pair of half groups each
        // (in the groups' order; the last half group may have its column to itself).
        L.mGroupColumn.assign(used.size(), {});
        L.mColumnGroups.assign(size_t(kTransformColumns), {-1, -1});
        int openHalf = -1;  // the column whose .zw is free
        for (size_t g = 0; g < used.size(); ++g) {
            InstanceLayout::Place& at = L.mGroupColumn[g];
            at.half = half[g];
            if (half[g] && openHalf >= 0) {
                at.column = openHalf, at.part = 1;
                L.mColumnGroups[size_t(openHalf)][1] = int(g);
                openHalf = -1;
                continue;
            }
            at.column = int(L.mColumnGroups.size());
            L.mColumnGroups.push_back({int(g), -1});
            if (half[g]) openHalf = at.column;
        }
        L.mColumns = int(L.mColumnGroups.size());
        L.mOps.assign(used.size(), {});
        using Op = InstanceLayout::Op;
        DepositParams probe;
        for (const GpuField& f : L.mFields) {
            Op op{Op::Derived, uint8_t(f.components), uint8_t(f.offset), 0, f.derive};
            if (f.param >= 0) {
                const Property& p = depositProperties().properties[size_t(f.param)];
                op.source = uint32_t(static_cast<char*>(p.field(&probe)) - reinterpret_cast<char*>(&probe));
                op.kind = p.type == PropType::Int || p.type == PropType::Enum ? Op::Int : p.type == PropType::Direction ? Op::Direction : Op::Floats;
            }
            L.mOps[size_t(f.group)].push_back(op);
        }
        return L;
    }();
    return layout;
}

const GpuField* InstanceLayout::find(const std::string& name) const {
    for (const GpuField& f : mFields)
        if (f.name == name) return &f;
    return nullptr;
}

uint32_t InstanceLayout::groupsOf(uint64_t rowFields) const {
    uint32_t g = 0;
    for (const GpuField& f : mFields)
        if (f.fields & rowFields) g |= 1u << f.group;
    return g;
}

uint32_t InstanceLayout::columnsOf(uint64_t rowFields) const {
    uint32_t c = 0;
    for (uint32_t g = groupsOf(rowFields); g; g &= g - 1) c |= 1u << columnOf(__builtin_ctz(g));
    if (rowFields & rowfield::kTransform) c |= (1u << kTransformColumns) - 1;
    return c;
}

void InstanceLayout::packColumn(int c, const InstanceColumns& in, glm::vec4& out) const {
    const std::array<int, 2>& groups = mColumnGroups[size_t(c)];
    if (!mGroupColumn[size_t(groups[0])].half) {
        packGroup(groups[0], in, out);
        return;
    }
    glm::vec4 v[2] = {glm::vec4(0.f), glm::vec4(0.f)};
    for (int k = 0; k < 2; ++k)
        if (groups[size_t(k)] >= 0) packGroup(groups[size_t(k)], in, v[k]);
    const uint32_t bits[4] = {glm::packHalf2x16({v[0].x, v[0].y}), glm::packHalf2x16({v[0].z, v[0].w}),
                              glm::packHalf2x16({v[1].x, v[1].y}), glm::packHalf2x16({v[1].z, v[1].w})};
    std::memcpy(&out, bits, sizeof bits);
}

// The rotation in 64 bits, "smallest three": the index of the quaternion's largest component (2
// bits; it is made positive and rebuilt from the unit length), then the other three in
// [-1/sqrt 2, 1/sqrt 2] at 20 bits each — a step of 1.3e-6 (snorm16 components, 3e-5, were the
// first try).
namespace {
constexpr float kInvSqrt2 = 0.70710678f;
constexpr uint32_t kSteps = (1u << 20) - 2;  // even: a zero component is exact
}  // namespace

void packTransform(const glm::mat4& m, glm::vec4& c0, glm::vec4& c1) {
    glm::vec3 s(glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2])));
    glm::mat3 r(1.f);
    for (int c = 0; c < 3; ++c)
        if (s[c] > 0.f) r[c] = glm::vec3(m[c]) / s[c];
    if (glm::determinant(r) < 0.f) s.x = -s.x, r[0] = -r[0];  // a mirror: the rotation stays proper
    const glm::quat q = glm::normalize(glm::quat_cast(r));
    float v[4] = {q.x, q.y, q.z, q.w};
    uint32_t k = 0;
    for (uint32_t i = 1; i < 4; ++i)
        if (std::fabs(v[i]) > std::fabs(v[k])) k = i;
    const float sign = v[k] < 0.f ? -1.f : 1.f;
    uint32_t u[3], n = 0;
    for (uint32_t i = 0; i < 4; ++i) {
        if (i == k) continue;
        const float x = std::clamp(sign * v[i] / kInvSqrt2, -1.f, 1.f);
        u[n++] = uint32_t(std::lround((x * 0.5f + 0.5f) * float(kSteps)));
    }
    const uint32_t bits[2] = {k | (u[0] << 2) | (u[1] << 22), (u[1] >> 10) | (u[2] << 10)};
    c0 = glm::vec4(glm::vec3(m[3]), s.x);
    std::memcpy(&c1, bits, sizeof bits);
    c1.z = s.y, c1.w = s.z;
}

glm::mat4 unpackTransform(const glm::vec4& c0, const glm::vec4& c1) {
    uint32_t bits[2];
    std::memcpy(bits, &c1, sizeof bits);
    const uint32_t k = bits[0] & 3u;
    const uint32_t u[3] = {(bits[0] >> 2) & 0xFFFFFu, (bits[0] >> 22) | ((bits[1] & 0x3FFu) << 10), (bits[1] >> 10) & 0xFFFFFu};
    float v[4], sum = 0.f;
    for (uint32_t i = 0, n = 0; i < 4; ++i) {
        if (i == k) continue;
        v[i] = (float(u[n++]) / float(kSteps) * 2.f - 1.f) * kInvSqrt2;
        sum += v[i] * v[i];
    }
    v[k] = std::sqrt(std::max(0.f, 1.f - sum));
    const glm::quat q = glm::normalize(glm::quat(v[3], v[0], v[1], v[2]));  // (w, x, y, z)
    glm::mat4 m(glm::mat3_cast(q));
    m[0] *= c0.w, m[1] *= c1.z, m[2] *= c1.w;
    m[3] = glm::vec4(glm::vec3(c0), 1.f);
    return m;
}

void InstanceLayout::value(const GpuField& f, const InstanceColumns& in, float out[4]) const {
    if (f.derive) {
        f.derive(in, out);
        return;
    }
    const Property& p = depositProperties().properties[size_t(f.param)];
    const void* at = p.field(const_cast<DepositParams*>(&in.params));
    switch (p.type) {
        case PropType::Int:
        case PropType::Enum: out[0] = float(*static_cast<const int*>(at)); break;
        case PropType::Float: out[0] = *static_cast<const float*>(at); break;
        case PropType::Vec2:
        case PropType::Range: {
            const glm::vec2 v = *static_cast<const glm::vec2*>(at);
            out[0] = v.x, out[1] = v.y;
            break;
        }
        case PropType::Direction: {
            // Unit, as the shader's dot products want it.
            const glm::vec3 d = *static_cast<const glm::vec3*>(at);
            const glm::vec3 n = glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(0, 1, 0);
            out[0] = n.x, out[1] = n.y, out[2] = n.z;
            break;
        }
        default: {
            const glm::vec3 v = *static_cast<const glm::vec3*>(at);
            out[0] = v.x, out[1] = v.y, out[2] = v.z;
            break;
        }
    }
}

void InstanceLayout::packGroup(int g, const InstanceColumns& in, glm::vec4& out) const {
    const char* base = reinterpret_cast<const char*>(&in.params);
    for (const Op& op : mOps[size_t(g)]) {
        switch (op.kind) {
            case Op::Floats: {
                const float* v = reinterpret_cast<const float*>(base + op.source);
                for (int c = 0; c < op.components; ++c) out[op.offset + c] = v[c];
                break;
            }
            case Op::Int: out[op.offset] = float(*reinterpret_cast<const int*>(base + op.source)); break;
            case Op::Direction: {
                // Unit, as the shader's dot products want it.
                const glm::vec3 d = *reinterpret_cast<const glm::vec3*>(base + op.source);
                const glm::vec3 n = glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(0, 1, 0);
                out[op.offset] = n.x, out[op.offset + 1] = n.y, out[op.offset + 2] = n.z;
                break;
            }
            case Op::Derived: {
                float v[4];
                op.derive(in, v);
                for (int c = 0; c < op.components; ++c) out[op.offset + c] = v[c];
                break;
            }
        }
    }
}

std::string InstanceLayout::glsl() const {
    static const char* swz = "xyzw";
    auto sw = [&](const GpuField& f) { return std::string(swz + f.offset, size_t(f.components)); };
    auto groupList = [&](const std::string& prefix, const std::string& suffix) {
        std::string s;
        for (int g = 0; g < mGroups; ++g) s += (g ? ", " : "") + prefix + std::to_string(g) + suffix;
        return s;
    };
    int floats = 0;
    for (const GpuField& f : mFields) floats += f.components;
    std::string s;
    s += "// instance_layout.glsl: generated by engine/render/InstanceLayout.cpp from the one declaration of an\n";
    s += "// instance's GPU row (docs/ARCHITECTURE.md, \"One GPU layout\"); not a file on disk. Needs common.glsl.\n";
    s += "#define SCREE_INSTANCE_GROUPS " + std::to_string(mGroups) + "\n";
    s += "vec4 unpackHalfGroup(vec4 c, bool high) {\n";
    s += "    uvec2 b = floatBitsToUint(high ? c.zw : c.xy);\n";
    s += "    return vec4(unpackHalf2x16(b.x), unpackHalf2x16(b.y));\n}\n";
    s += "struct InstanceParams {\n";
    for (const GpuField& f : mFields)
        s += "    " + f.glslType() + " " + f.name + ";  // g" + std::to_string(f.group) + "." + sw(f) + (f.half ? " (half)" : "") + ": " + f.help + "\n";
    s += "};\n";
    s += "InstanceParams unpackInstanceParams(" + groupList("vec4 g", "") + ") {\n    InstanceParams p;\n";
    for (const GpuField& f : mFields) s += "    p." + f.name + " = g" + std::to_string(f.group) + "." + sw(f) + ";\n";
    s += "    return p;\n}\n";
    // Group g of row i: its column as it is, or its half of a half column unpacked.
    auto read = [&](int g, const char* row) {
        const std::string col = "instanceColumn(" + std::to_string(columnOf(g)) + ", " + row + ")";
        if (!groupIsHalf(g)) return col;
        return std::string("unpackHalfGroup(") + col + ", " + (partOf(g) ? "true" : "false") + ")";
    };
    std::string reads;
    for (int g = 0; g < mGroups; ++g) reads += (g ? ", " : "") + read(g, "i");
    s += "InstanceParams readInstanceParams(int i) { return unpackInstanceParams(" + reads + "); }\n";
    s += "#define SCREE_INSTANCE_VARYINGS";
    for (int g = 0; g < mGroups; ++g) s += " flat vec4 g" + std::to_string(g) + ";";
    s += "\n#define SCREE_WRITE_INSTANCE_VARYINGS(i)";
    for (int g = 0; g < mGroups; ++g) s += " v.g" + std::to_string(g) + " = " + read(g, "i") + ";";
    s += "\n#define SCREE_VARYING_INSTANCE_PARAMS unpackInstanceParams(" + groupList("v.g", "") + ")\n";
    s += "// Every field's components in declaration order (the layout test reads them back).\n";
    s += "#define SCREE_INSTANCE_FLOATS " + std::to_string(floats) + "\n";
    s += "void instanceParamFloats(InstanceParams p, out float f[SCREE_INSTANCE_FLOATS]) {\n";
    int k = 0;
    for (const GpuField& f : mFields)
        for (int c = 0; c < f.components; ++c)
            s += "    f[" + std::to_string(k++) + "] = p." + f.name + (f.components > 1 ? std::string(".") + swz[c] : std::string()) + ";\n";
    s += "}\n";
    return s;
}

}  // namespace scree::gpu
