#include "deposit/DepositParams.h"

#include <cstring>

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

void DepositOverride::set(const char* name, float v) {
    const ParamInfo* info = findDepositParam(name);
    assert(info && info->type != ParamType::Vec3);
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

void DepositOverride::applyTo(DepositParams& p) const {
    for (size_t i = 0; i < std::size(kParams); ++i) {
        if (!isSet(i)) continue;
        const ParamInfo& info = kParams[i];
        switch (info.type) {
            case ParamType::Float: at<float>(p, info.offset) = at<float>(values, info.offset); break;
            case ParamType::Int: at<int>(p, info.offset) = at<int>(values, info.offset); break;
            case ParamType::Vec3: at<glm::vec3>(p, info.offset) = at<glm::vec3>(values, info.offset); break;
        }
    }
}

bool DepositOverride::operator==(const DepositOverride& o) const {
    if (mask != o.mask) return false;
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
        }
    }
    return j;
}

}  // namespace scree
