// The deposit shader's scalar parameters (the article's names, DESIGN.md §4), one block per
// instance. A parameter table describes every field (name, type, range) so that JSON reading and
// writing, per-instance overrides and, later, animation tracks address parameters by name.
//
//   DepositParams p;                       // article-like snow defaults
//   DepositOverride o;  o.set("coverage", 0.8f);
//   o.applyTo(p);                          // p.coverage == 0.8
#pragma once
#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <string>

#include "core/Json.h"

namespace scree {

enum class DepositProfile : int {
    Dot = 0,         // facing = dot(n, dir): the article's main method
    Smoothstep = 1,  // the FAQ's wind-blown profile: pow(smoothstep(0,1,(1.5-|n-dir|)/1.5), 0.5)
};

struct DepositParams {
    float coverage = 0.5f;          // DepositCoverage, [0,1]
    float transition = 4.0f;        // DepositTransition: contrast of the mask edge
    float thickness = 0.6f;         // DepositThickness
    float shadowWidth = 0.15f;      // ShadowWidth
    glm::vec3 shadowColor{0.55f, 0.55f, 0.6f};  // ShadowColor (linear); white hides it
    glm::vec3 direction{0.f, 1.f, 0.f};         // DepositDirection (world), normalised on use
    int profile = 0;                            // DepositProfile
    float specularStrength = 0.25f;             // SpecularStrength
    float specularDepositStrength = 0.6f;       // SpecularDepositStrength
    float glossiness = 12.f;                    // Glossiness (Phong exponent)
    float glossinessDeposit = 40.f;             // GlossinessDeposit
    float depositTiling = 3.f;                  // DepositTiling
    float normalDepositStrength = 0.6f;         // NormalDepositStrength
    float detailTiling = 5.f;                   // tiling of DiffuseDetail and NormalDetail
    glm::vec3 rimLight{0.08f, 0.08f, 0.09f};    // RimLight
    glm::vec3 rimLightDeposit{0.35f, 0.38f, 0.45f};  // RimLightDeposit
    float rimPower = 4.f;                       // RimPower
};

enum class ParamType { Float, Vec3, Int };

struct ParamInfo {
    const char* name;  // JSON key
    ParamType type;
    size_t offset;     // into DepositParams
    float lo, hi;      // allowed range (per component)
};

std::span<const ParamInfo> depositParamTable();
const ParamInfo* findDepositParam(const std::string& name);

// A partial set of parameters: the values of the fields whose bit is set in `mask`.
struct DepositOverride {
    DepositParams values;
    uint64_t mask = 0;

    bool empty() const { return mask == 0; }
    bool isSet(size_t index) const { return (mask >> index) & 1u; }
    void set(const char* name, float v);
    void set(const char* name, glm::vec3 v);
    void applyTo(DepositParams& p) const;
    bool operator==(const DepositOverride& o) const;
};

// Reads every parameter present in `obj` (all are optional) into `out`; bits set in `setMask`.
void readDepositParams(JsonObject& obj, DepositParams& out, uint64_t* setMask);
// Writes the parameters selected by `mask` (all when ~0) into a JSON object.
OrderedJson writeDepositParams(const DepositParams& p, uint64_t mask = ~0ull);

}  // namespace scree
