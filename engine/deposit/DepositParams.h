// The deposit shader's parameters (the article's names, docs/ARCHITECTURE.md, "The deposit shader"), one block per instance,
// described by a property table (core/Property.h) that drives reading, writing, overrides,
// addresses and, later, animation tracks.
//
//   DepositParams p;                       // article-like snow defaults
//   DepositOverride o;  o.set("coverage", 0.8f);
//   o.applyTo(p);                          // p.coverage == 0.8
//   const Property* c = depositProperties().find("coverage");   // range [0, 1], linear
#pragma once
#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>

#include "core/Property.h"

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
    // Beyond the article (docs/ARCHITECTURE.md, "The deposit shader"; README "Deposit presets"):
    glm::vec3 depositColor{1.f, 1.f, 1.f};      // multiplies the deposit's diffuse (the merged variant's colouriser)
    float crevice = 0.f;                        // deposit gathering in crevices (dark CavityMap): moss > 0
    float shelter = 1.f;                        // how much a sheltered surface loses its deposit, [0,1]
    glm::vec2 textureOffset{0.f};               // deposit texture offset (tiles)
    float textureRotation = 0.f;                // deposit texture rotation (degrees)
    // A deposit line (a snow line): below `line` (world height, m) no deposit, full coverage from
    // `line + lineBand` up, a linear fade between. The default line is far below any ground: off.
    float line = -1e6f;
    float lineBand = 8.f;
    bool operator==(const DepositParams&) const = default;
};

// Every deposit parameter, in a fixed order (an override's mask bit i is property i).
const PropertyTable& depositProperties();
constexpr size_t kDepositParamCount = 24;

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
    // Programmatic setters (no range check; setValue() checks).
    void set(const char* name, float v);  // Float and Int (profile) parameters
    void set(const char* name, glm::vec3 v);
    void set(const char* name, glm::vec2 v);
    // By table index: a value checked against the property, or monostate to unset it.
    Status setValue(size_t index, const PropValue& v);
    PropValue value(size_t index) const;  // monostate when not set
    void applyTo(DepositParams& p) const;
    bool operator==(const DepositOverride& o) const;  // same mask, preset and set values
};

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
    // Applies this instance's draw to `p` (deterministic in seed and id): drawVariation + applyVariation.
    void apply(DepositParams& p, uint32_t layerSeed, uint32_t id) const;
};
const PropertyTable& variationProperties();

// One instance's variation, drawn once from (layer seed, id) and the amounts, and applied to any
// base parameters: the world caches draws so that an edit of the layer's base re-applies them
// without drawing again. applyVariation(p, drawVariation(v, seed, id)) == v.apply(p, seed, id).
struct VariationDraw {
    bool any = false;
    float coverage = 0.f;                    // added, then clamped to [0, 1]
    bool tilt = false;
    float cosT = 1.f, sinT = 0.f, cosPhi = 1.f, sinPhi = 0.f;  // the direction's cone
    bool hue = false;
    float hueCos = 1.f, hueSin = 0.f;        // rotation about the grey axis
    bool value = false;
    float valueScale = 1.f;
    glm::vec2 textureOffset{0.f};
    float textureRotation = 0.f;
};
VariationDraw drawVariation(const DepositVariation& v, uint32_t layerSeed, uint32_t id);
void applyVariation(DepositParams& p, const VariationDraw& d);

// Turns a linear RGB colour's hue by `degrees` about the grey axis (a rotation that keeps its
// luminance-ish grey level; white stays white).
glm::vec3 rotateHue(const glm::vec3& rgb, float degrees);

}  // namespace scree
