#include "deposit/DepositParams.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/Rng.h"

namespace scree {
namespace {
// G: the deposit shader reads it as it is, so it travels in every instance's GPU row
// (render/InstanceLayout.cpp lays those rows out from these flags; a parameter the shader reads
// only through a derived value, such as the texture's rotation, has none).
// F: it travels as a 32-bit float (a height or a texture coordinate, where 2^-11 of the value is
// more than a pixel); the rest travel as half floats (11 significant bits: colours, a band width,
// unit directions, factors and exponents, whose relative error of 2^-11 moves no pixel by 1/255),
// see render/InstanceLayout.cpp.
#define G prop::kGpu
#define F (prop::kGpu | prop::kGpuFloat)
#define P(key, type, member, lo, hi, unit, interp, flags, help) \
    Property { key, PropType::type, SCREE_FIELD(DepositParams, member), lo, hi, unit, Interp::interp, {}, flags, help }

// The article's parameters first, in its order, then ours. The order is the override mask's.
const Property kDeposit[] = {
    P("coverage", Float, coverage, 0.f, 1.f, "", Linear, G, "DepositCoverage: how far the deposit reaches down from the faces that meet it"),
    P("transition", Float, transition, 0.01f, 1000.f, "", Linear, G, "DepositTransition: contrast of the deposit's edge"),
    P("thickness", Float, thickness, 0.f, 100.f, "", Linear, G, "DepositThickness: how much the deposit hides crevices and bumps"),
    P("shadow_width", Float, shadowWidth, -2.f, 2.f, "", Linear, G, "ShadowWidth: the band of drop shadow below the deposit's edge"),
    P("shadow_color", Color, shadowColor, 0.f, 1.f, "", Color, G, "ShadowColor: the drop shadow's tint (linear; white hides it)"),
    P("direction", Direction, direction, -1e6f, 1e6f, "", Slerp, G, "DepositDirection: where the deposit comes from (world)"),
    P("profile", Int, profile, 0.f, 1.f, "", Step, G, "0: facing by dot product; 1: the FAQ's wind-blown smoothstep profile"),
    P("specular_strength", Float, specularStrength, 0.f, 100.f, "", Linear, G, "SpecularStrength of the bare surface"),
    P("specular_deposit_strength", Float, specularDepositStrength, 0.f, 100.f, "", Linear, G, "SpecularDepositStrength"),
    P("glossiness", Float, glossiness, 1.f, 10000.f, "", Linear, G, "Glossiness (Phong exponent) of the bare surface"),
    P("glossiness_deposit", Float, glossinessDeposit, 1.f, 10000.f, "", Linear, G, "GlossinessDeposit (Phong exponent)"),
    P("deposit_tiling", Float, depositTiling, 0.001f, 1000.f, "1/uv", Linear, 0, "DepositTiling: repeats per UV unit (per metre when triplanar)"),
    P("normal_deposit_strength", Float, normalDepositStrength, 0.f, 10.f, "", Linear, G, "NormalDepositStrength"),
    P("detail_tiling", Float, detailTiling, 0.001f, 1000.f, "1/uv", Linear, F, "DetailTiling of the detail maps"),
    P("rim_light", Color, rimLight, 0.f, 100.f, "", Color, G, "RimLight of the bare surface"),
    P("rim_light_deposit", Color, rimLightDeposit, 0.f, 100.f, "", Color, G, "RimLightDeposit"),
    P("rim_power", Float, rimPower, 0.01f, 1000.f, "", Linear, G, "RimPower: how tight the rim light hugs the silhouette"),
    P("deposit_color", Color, depositColor, 0.f, 10.f, "", Color, G, "Multiplies the deposit's colour (linear RGB)"),
    P("crevice", Float, crevice, -4.f, 4.f, "", Linear, G, "Deposit that gathers in crevices (dark cavity map): moss"),
    P("shelter", Float, shelter, 0.f, 1.f, "", Linear, G, "How much a surface hidden from the direction loses its deposit"),
    P("texture_offset", Vec2, textureOffset, -1e6f, 1e6f, "tiles", Linear, F, "Offset of the deposit texture"),
    P("texture_rotation", Float, textureRotation, -3600.f, 3600.f, "deg", Linear, 0, "Rotation of the deposit texture"),
    withOff(labelled(P("line", Float, line, -1e6f, 1e6f, "m", Linear, F, "Deposit line: no deposit below this height (a snow line); animate it down for snow settling from the peaks"),
                     "Deposit line"),
            -1e5f, "off"),
    P("line_band", Float, lineBand, 0.01f, 1e4f, "m", Linear, G, "Height over which the deposit fades in above the line"),
};
#undef P
#undef G
#undef F
static_assert(std::size(kDeposit) == kDepositParamCount && kDepositParamCount <= 64, "override mask is 64 bits");
const DepositParams kDepositDefaults{};
const PropertyTable kDepositTable{"deposit", kDeposit, &kDepositDefaults};

#define V(key, member, hi, unit, help) \
    Property { key, PropType::Float, SCREE_FIELD(DepositVariation, member), 0.f, hi, unit, Interp::Linear, {}, 0, help }
const Property kVariation[] = {
    V("coverage", coverage, 1.f, "", "Each instance's coverage moves by up to this much, either way"),
    V("direction", direction, 180.f, "deg", "Each instance's direction tilts by up to this angle"),
    V("hue", hue, 180.f, "deg", "Each instance's deposit colour turns its hue by up to this much"),
    V("value", value, 1.f, "", "Each instance's deposit colour brightens or darkens by up to this fraction"),
    V("texture_offset", textureOffset, 1e4f, "tiles", "Each instance's deposit texture shifts by up to this much"),
    V("texture_rotation", textureRotation, 180.f, "deg", "Each instance's deposit texture turns by up to this much"),
};
#undef V
const DepositVariation kVariationDefaults{};
const PropertyTable kVariationTable{"variation", kVariation, &kVariationDefaults};

size_t indexOf(const char* name) {
    const int i = kDepositTable.indexOf(name);
    assert(i >= 0);
    return size_t(i);
}
}  // namespace

const PropertyTable& depositProperties() { return kDepositTable; }
const PropertyTable& variationProperties() { return kVariationTable; }

bool validPresetName(const std::string& name) {
    if (name.empty() || name.size() > 64) return false;
    for (char c : name)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) return false;
    return true;
}

void DepositOverride::set(const char* name, float v) {
    const size_t i = indexOf(name);
    visitField(kDeposit[i], &values, [&](auto& f) {
        using T = std::remove_cvref_t<decltype(f)>;
        if constexpr (std::is_same_v<T, float>) f = v;
        else if constexpr (std::is_same_v<T, int>) f = static_cast<int>(v);
        else assert(!"not a scalar parameter");
    });
    mask |= 1ull << i;
}

void DepositOverride::set(const char* name, glm::vec3 v) {
    const size_t i = indexOf(name);
    assert(kDeposit[i].type == PropType::Color || kDeposit[i].type == PropType::Direction);
    *static_cast<glm::vec3*>(kDeposit[i].field(&values)) = v;
    mask |= 1ull << i;
}

void DepositOverride::set(const char* name, glm::vec2 v) {
    const size_t i = indexOf(name);
    assert(kDeposit[i].type == PropType::Vec2);
    *static_cast<glm::vec2*>(kDeposit[i].field(&values)) = v;
    mask |= 1ull << i;
}

Status DepositOverride::setValue(size_t index, const PropValue& v) {
    assert(index < kDepositParamCount);
    if (std::holds_alternative<std::monostate>(v)) {
        mask &= ~(1ull << index);
        // The stored value goes back to the default, so an unset field holds no stale data.
        copyProperties(PropertyTable{"", std::span<const Property>(&kDeposit[index], 1), &kDepositDefaults}, &kDepositDefaults, &values);
        return okStatus();
    }
    if (Status s = scree::setValue(kDeposit[index], &values, v); !s) return s;
    mask |= 1ull << index;
    return okStatus();
}

PropValue DepositOverride::value(size_t index) const {
    if (!isSet(index)) return std::monostate{};
    return getValue(kDeposit[index], &values);
}

void DepositOverride::applyTo(DepositParams& p) const {
    for (size_t i = 0; i < kDepositParamCount; ++i) {
        if (!isSet(i)) continue;
        visitField(kDeposit[i], &p, [&](auto& dst) {
            using T = std::remove_cvref_t<decltype(dst)>;
            dst = *static_cast<const T*>(kDeposit[i].field(const_cast<DepositParams*>(&values)));
        });
    }
}

bool DepositOverride::operator==(const DepositOverride& o) const {
    if (mask != o.mask || preset != o.preset) return false;
    DepositParams a, b;
    applyTo(a);
    o.applyTo(b);
    return std::memcmp(&a, &b, sizeof a) == 0;
}

glm::vec3 rotateHue(const glm::vec3& rgb, float degrees) {
    // Rodrigues' rotation about the grey axis (1,1,1)/sqrt(3).
    const float a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
    const glm::vec3 k(0.57735027f);
    return rgb * c + glm::cross(k, rgb) * s + k * glm::dot(k, rgb) * (1.f - c);
}

VariationDraw drawVariation(const DepositVariation& v, uint32_t layerSeed, uint32_t id) {
    VariationDraw d;
    if (!v.any()) return d;
    d.any = true;
    // Its own stream, so the scatter's draws (same seed and id) are not repeated here.
    Rng r(splitmix64((uint64_t(layerSeed) << 32) ^ id), 0x5EED0FDE905170ull);
    const float u0 = r.uniform(), u1 = r.uniform(), u2 = r.uniform(), u3 = r.uniform(), u4 = r.uniform(),
                u5 = r.uniform(), u6 = r.uniform(), u7 = r.uniform();
    d.coverage = v.coverage * (2.f * u0 - 1.f);
    if (v.direction > 0.f) {
        // Uniform over the cap of half-angle `direction` around the direction.
        d.tilt = true;
        const float cosMax = std::cos(glm::radians(std::min(v.direction, 180.f)));
        d.cosT = 1.f - u1 * (1.f - cosMax);
        d.sinT = std::sqrt(std::max(0.f, 1.f - d.cosT * d.cosT));
        const float phi = 6.2831853f * u2;
        d.cosPhi = std::cos(phi);
        d.sinPhi = std::sin(phi);
    }
    if (v.hue > 0.f) {
        d.hue = true;
        const float a = glm::radians(v.hue * (2.f * u3 - 1.f));
        d.hueCos = std::cos(a);
        d.hueSin = std::sin(a);
    }
    if (v.value > 0.f) {
        d.value = true;
        d.valueScale = std::max(0.f, 1.f + v.value * (2.f * u4 - 1.f));
    }
    d.textureOffset = glm::vec2(u5, u6) * v.textureOffset;
    d.textureRotation = v.textureRotation * (2.f * u7 - 1.f);
    return d;
}

void applyVariation(DepositParams& p, const VariationDraw& d) {
    if (!d.any) return;
    p.coverage = std::clamp(p.coverage + d.coverage, 0.f, 1.f);
    if (d.tilt) {
        glm::vec3 dir = glm::length(p.direction) > 1e-6f ? glm::normalize(p.direction) : glm::vec3(0, 1, 0);
        glm::vec3 t = glm::normalize(glm::cross(std::fabs(dir.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0), dir));
        glm::vec3 b = glm::cross(dir, t);
        p.direction = dir * d.cosT + (t * d.cosPhi + b * d.sinPhi) * d.sinT;
    }
    if (d.hue) {
        const glm::vec3 k(0.57735027f), rgb = p.depositColor;
        p.depositColor = glm::max(rgb * d.hueCos + glm::cross(k, rgb) * d.hueSin + k * glm::dot(k, rgb) * (1.f - d.hueCos), glm::vec3(0.f));
    }
    if (d.value) p.depositColor *= d.valueScale;
    p.textureOffset += d.textureOffset;
    p.textureRotation += d.textureRotation;
}

void DepositVariation::apply(DepositParams& p, uint32_t layerSeed, uint32_t id) const {
    applyVariation(p, drawVariation(*this, layerSeed, id));
}

}  // namespace scree
