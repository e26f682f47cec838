#include "deposit/DepositParams.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/Rng.h"

namespace scree {
namespace {
#define SCREE_PARAM(key, type, field, lo, hi) \
    ParamInfo { key, ParamType::type, offsetof(DepositParams, field), lo, hi }

const ParamInfo kParams[] = {
    SCREE_PARAM("coverage", Float, coverage, 0.f, 1.f),
    SCREE_PARAM("transition", Float, transition, 0.01f, 1000.f),
    SCREE_PARAM("thickness", Float, thickness, 0.f, 100.f),
    SCREE_PARAM("shadow_width", Float, shadowWidth, -2.f, 2.f),
    SCREE_PARAM("shadow_color", Vec3, shadowColor, 0.f, 1.f),
    SCREE_PARAM("direction", Vec3, direction, -1e6f, 1e6f),
    SCREE_PARAM("profile", Int, profile, 0.f, 1.f),
    SCREE_PARAM("specular_strength", Float, specularStrength, 0.f, 100.f),
    SCREE_PARAM("specular_deposit_strength", Float, specularDepositStrength, 0.f, 100.f),
    SCREE_PARAM("glossiness", Float, glossiness, 1.f, 10000.f),
    SCREE_PARAM("glossiness_deposit", Float, glossinessDeposit, 1.f, 10000.f),
    SCREE_PARAM("deposit_tiling", Float, depositTiling, 0.001f, 1000.f),
    SCREE_PARAM("normal_deposit_strength", Float, normalDepositStrength, 0.f, 10.f),
    SCREE_PARAM("detail_tiling", Float, detailTiling, 0.001f, 1000.f),
    SCREE_PARAM("rim_light", Vec3, rimLight, 0.f, 100.f),
    SCREE_PARAM("rim_light_deposit", Vec3, rimLightDeposit, 0.f, 100.f),
    SCREE_PARAM("rim_power", Float, rimPower, 0.01f, 1000.f),
    SCREE_PARAM("deposit_color", Vec3, depositColor, 0.f, 10.f),
    SCREE_PARAM("crevice", Float, crevice, -4.f, 4.f),
    SCREE_PARAM("shelter", Float, shelter, 0.f, 1.f),
    SCREE_PARAM("texture_offset", Vec2, textureOffset, -1e6f, 1e6f),
    SCREE_PARAM("texture_rotation", Float, textureRotation, -3600.f, 3600.f),
};
#undef SCREE_PARAM
static_assert(std::size(kParams) <= 64, "override mask is 64 bits");

template <class T>
T& at(DepositParams& p, size_t offset) {
    return *reinterpret_cast<T*>(reinterpret_cast<char*>(&p) + offset);
}
template <class T>
const T& at(const DepositParams& p, size_t offset) {
    return *reinterpret_cast<const T*>(reinterpret_cast<const char*>(&p) + offset);
}
}  // namespace

std::span<const ParamInfo> depositParamTable() { return kParams; }

const ParamInfo* findDepositParam(const std::string& name) {
    for (const ParamInfo& info : kParams)
        if (name == info.name) return &info;
    return nullptr;
}

size_t depositParamIndex(const char* name) {
    const ParamInfo* info = findDepositParam(name);
    assert(info);
    return size_t(info - kParams);
}

bool validPresetName(const std::string& name) {
    if (name.empty() || name.size() > 64) return false;
    for (char c : name)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) return false;
    return true;
}

void DepositOverride::set(const char* name, float v) {
    const ParamInfo* info = findDepositParam(name);
    assert(info && (info->type == ParamType::Float || info->type == ParamType::Int));
    if (info->type == ParamType::Int) at<int>(values, info->offset) = static_cast<int>(v);
    else at<float>(values, info->offset) = v;
    mask |= 1ull << (info - kParams);
}

void DepositOverride::set(const char* name, glm::vec3 v) {
    const ParamInfo* info = findDepositParam(name);
    assert(info && info->type == ParamType::Vec3);
    at<glm::vec3>(values, info->offset) = v;
    mask |= 1ull << (info - kParams);
}

void DepositOverride::set(const char* name, glm::vec2 v) {
    const ParamInfo* info = findDepositParam(name);
    assert(info && info->type == ParamType::Vec2);
    at<glm::vec2>(values, info->offset) = v;
    mask |= 1ull << (info - kParams);
}

void DepositOverride::applyTo(DepositParams& p) const {
    for (size_t i = 0; i < std::size(kParams); ++i) {
        if (!isSet(i)) continue;
        const ParamInfo& info = kParams[i];
        switch (info.type) {
            case ParamType::Float: at<float>(p, info.offset) = at<float>(values, info.offset); break;
            case ParamType::Int: at<int>(p, info.offset) = at<int>(values, info.offset); break;
            case ParamType::Vec3: at<glm::vec3>(p, info.offset) = at<glm::vec3>(values, info.offset); break;
            case ParamType::Vec2: at<glm::vec2>(p, info.offset) = at<glm::vec2>(values, info.offset); break;
        }
    }
}

bool DepositOverride::operator==(const DepositOverride& o) const {
    if (mask != o.mask || preset != o.preset) return false;
    DepositParams a, b;
    applyTo(a);
    o.applyTo(b);
    return std::memcmp(&a, &b, sizeof a) == 0;
}

void readDepositParams(JsonObject& obj, DepositParams& out, uint64_t* setMask) {
    for (size_t i = 0; i < std::size(kParams); ++i) {
        const ParamInfo& info = kParams[i];
        bool got = false;
        switch (info.type) {
            case ParamType::Float: got = obj.number(info.name, at<float>(out, info.offset), info.lo, info.hi); break;
            case ParamType::Int:
                got = obj.integer(info.name, at<int>(out, info.offset), static_cast<int>(info.lo), static_cast<int>(info.hi));
                break;
            case ParamType::Vec3: got = obj.vec3(info.name, at<glm::vec3>(out, info.offset), info.lo, info.hi); break;
            case ParamType::Vec2: got = obj.vec2(info.name, at<glm::vec2>(out, info.offset), info.lo, info.hi); break;
        }
        if (got && setMask) *setMask |= 1ull << i;
    }
}

OrderedJson writeDepositParams(const DepositParams& p, uint64_t mask) {
    OrderedJson j = OrderedJson::object();
    for (size_t i = 0; i < std::size(kParams); ++i) {
        if (!((mask >> i) & 1u)) continue;
        const ParamInfo& info = kParams[i];
        switch (info.type) {
            case ParamType::Float: j[info.name] = at<float>(p, info.offset); break;
            case ParamType::Int: j[info.name] = at<int>(p, info.offset); break;
            case ParamType::Vec3: {
                const glm::vec3& v = at<glm::vec3>(p, info.offset);
                j[info.name] = {v.x, v.y, v.z};
                break;
            }
            case ParamType::Vec2: {
                const glm::vec2& v = at<glm::vec2>(p, info.offset);
                j[info.name] = {v.x, v.y};
                break;
            }
        }
    }
    return j;
}

void readDepositOverride(JsonObject& obj, DepositOverride& out, JsonErrors& errs) {
    if (obj.string("preset", out.preset) && !validPresetName(out.preset))
        errs.fail(obj.pathOf("preset"), "\"" + out.preset.substr(0, 64) + "\" is not a preset name (1-64 of a-z, 0-9, _ and -)");
    readDepositParams(obj, out.values, &out.mask);
    if (!errs.failed() && ((out.mask >> depositParamIndex("direction")) & 1u) && glm::length(out.values.direction) < 1e-6f)
        errs.fail(obj.pathOf("direction"), "direction must not be the zero vector");
    obj.finish();
}

OrderedJson writeDepositOverride(const DepositOverride& o) {
    OrderedJson j = OrderedJson::object();
    if (!o.preset.empty()) j["preset"] = o.preset;
    const OrderedJson params = writeDepositParams(o.values, o.mask);  // items() must not outlive it
    for (const auto& [k, v] : params.items()) j[k] = v;
    return j;
}

glm::vec3 rotateHue(const glm::vec3& rgb, float degrees) {
    // Rodrigues' rotation about the grey axis (1,1,1)/sqrt(3).
    const float a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
    const glm::vec3 k(0.57735027f);
    return rgb * c + glm::cross(k, rgb) * s + k * glm::dot(k, rgb) * (1.f - c);
}

void DepositVariation::apply(DepositParams& p, uint32_t layerSeed, uint32_t id) const {
    if (!any()) return;
    // Its own stream, so the scatter's draws (same seed and id) are not repeated here.
    Rng r(splitmix64((uint64_t(layerSeed) << 32) ^ id), 0x5EED0FDE905170ull);
    const float u0 = r.uniform(), u1 = r.uniform(), u2 = r.uniform(), u3 = r.uniform(), u4 = r.uniform(),
                u5 = r.uniform(), u6 = r.uniform(), u7 = r.uniform();
    p.coverage = std::clamp(p.coverage + coverage * (2.f * u0 - 1.f), 0.f, 1.f);
    if (direction > 0.f) {
        // Uniform over the cap of half-angle `direction` around the direction.
        glm::vec3 d = glm::length(p.direction) > 1e-6f ? glm::normalize(p.direction) : glm::vec3(0, 1, 0);
        const float cosMax = std::cos(glm::radians(std::min(direction, 180.f)));
        const float cosT = 1.f - u1 * (1.f - cosMax), sinT = std::sqrt(std::max(0.f, 1.f - cosT * cosT));
        const float phi = 6.2831853f * u2;
        glm::vec3 t = glm::normalize(glm::cross(std::fabs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0), d));
        glm::vec3 b = glm::cross(d, t);
        p.direction = d * cosT + (t * std::cos(phi) + b * std::sin(phi)) * sinT;
    }
    if (hue > 0.f) p.depositColor = glm::max(rotateHue(p.depositColor, hue * (2.f * u3 - 1.f)), glm::vec3(0.f));
    if (value > 0.f) p.depositColor *= std::max(0.f, 1.f + value * (2.f * u4 - 1.f));
    p.textureOffset += glm::vec2(u5, u6) * textureOffset;
    p.textureRotation += textureRotation * (2.f * u7 - 1.f);
}

void readDepositVariation(JsonObject& o, DepositVariation& v) {
    o.number("coverage", v.coverage, 0.f, 1.f);
    o.number("direction", v.direction, 0.f, 180.f);
    o.number("hue", v.hue, 0.f, 180.f);
    o.number("value", v.value, 0.f, 1.f);
    o.number("texture_offset", v.textureOffset, 0.f, 1e4f);
    o.number("texture_rotation", v.textureRotation, 0.f, 180.f);
    o.finish();
}

OrderedJson writeDepositVariation(const DepositVariation& v) {
    return OrderedJson{{"coverage", v.coverage}, {"direction", v.direction}, {"hue", v.hue}, {"value", v.value},
                       {"texture_offset", v.textureOffset}, {"texture_rotation", v.textureRotation}};
}

}  // namespace scree
