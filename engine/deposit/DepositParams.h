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
#include <glm/vec2.hpp>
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
    // Beyond the article (DESIGN.md §4, README "Deposit presets"):
    glm::vec3 depositColor{1.f, 1.f, 1.f};      // multiplies the deposit's diffuse (the merged variant's colouriser)
    float crevice = 0.f;                        // deposit gathering in crevices (dark CavityMap): moss > 0
    float shelter = 1.f;                        // how much a sheltered surface loses its deposit, [0,1]
    glm::vec2 textureOffset{0.f};               // deposit texture offset (tiles)
    float textureRotation = 0.f;                // deposit texture rotation (degrees)
    bool operator==(const DepositParams&) const = default;
};

enum class ParamType { Float, Vec3, Int, Vec2 };

struct ParamInfo {
    const char* name;  // JSON key
    ParamType type;
    size_t offset;     // into DepositParams
    float lo, hi;      // allowed range (per component)
};

std::span<const ParamInfo> depositParamTable();
const ParamInfo* findDepositParam(const std::string& name);

// Index of a parameter in depositParamTable() (for DepositOverride::isSet).
size_t depositParamIndex(const char* name);

// A preset name: 1 to 64 characters of [a-z0-9_-] (it names a file).
bool validPresetName(const std::string& name);

// A partial set of parameters: the values of the fields whose bit is set in `mask`, and
// optionally a preset (by name) that replaces the one inherited.
struct DepositOverride {
    DepositParams values;
    uint64_t mask = 0;
    std::string preset;  // empty: inherited

    bool empty() const { return mask == 0 && preset.empty(); }
    bool isSet(size_t index) const { return (mask >> index) & 1u; }
    void set(const char* name, float v);
    void set(const char* name, glm::vec3 v);
    void set(const char* name, glm::vec2 v);
    void applyTo(DepositParams& p) const;
    bool operator==(const DepositOverride& o) const;
};

// Reads every parameter present in `obj` (all are optional) into `out`; bits set in `setMask`.
void readDepositParams(JsonObject& obj, DepositParams& out, uint64_t* setMask);
// Writes the parameters selected by `mask` (all when ~0) into a JSON object.
OrderedJson writeDepositParams(const DepositParams& p, uint64_t mask = ~0ull);
// An override object: "preset" (a name) plus any parameters; finishes `obj` (unknown keys fail).
void readDepositOverride(JsonObject& obj, DepositOverride& out, JsonErrors& errs);
OrderedJson writeDepositOverride(const DepositOverride& o);

// Per-layer variation that hides repetition: every instance draws its own offsets, within these
// ranges, from (layer seed, instance id); the layout does not depend on them.
struct DepositVariation {
    float coverage = 0.f;         // +- this much coverage
    float direction = 0.f;        // degrees: the direction tilts by up to this much, any azimuth
    float hue = 0.f;              // degrees: the deposit colour's hue turns by +- this much
    float value = 0.f;            // the deposit colour's brightness scales by 1 +- this much
    float textureOffset = 0.f;    // tiles: the deposit texture shifts by up to this much on each axis
    float textureRotation = 0.f;  // degrees: the deposit texture turns by +- this much

    bool any() const { return coverage > 0 || direction > 0 || hue > 0 || value > 0 || textureOffset > 0 || textureRotation > 0; }
    bool operator==(const DepositVariation&) const = default;
    // Applies this instance's draw to `p` (deterministic in seed and id).
    void apply(DepositParams& p, uint32_t layerSeed, uint32_t id) const;
};
void readDepositVariation(JsonObject& obj, DepositVariation& out);
OrderedJson writeDepositVariation(const DepositVariation& v);

// Turns a linear RGB colour's hue by `degrees` about the grey axis (a rotation that keeps its
// luminance-ish grey level; white stays white).
glm::vec3 rotateHue(const glm::vec3& rgb, float degrees);

}  // namespace scree
