// A scatter layer's tables and the small pieces of its data (scatter/Scatter.h): the property
// tables of layers and of their override records, the instance's matrix, an asset's bounding
// radius and support points, a density mask's value.
#define GLM_ENABLE_EXPERIMENTAL
#include "scatter/Scatter.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>

namespace scree {

// [SECTION] Tables
namespace {
const EnumName kRotations[] = {{"yaw", int(RotationMode::Yaw)}, {"random", int(RotationMode::Random)}};
const EnumName kPoisson[] = {{"sweep", int(PoissonMode::Sweep)}, {"tiles", int(PoissonMode::Tiles)}};
static_assert(sizeof(RotationMode) == sizeof(int) && sizeof(PoissonMode) == sizeof(int));  // Enum properties store the int

#define L(key, type, member, lo, hi, unit, flags, help) \
    Property { key, PropType::type, SCREE_FIELD(ScatterLayer, member), lo, hi, unit, Interp::None, {}, flags, help }
#define LE(key, member, names, help) \
    Property { key, PropType::Enum, SCREE_FIELD(ScatterLayer, member), 0.f, 0.f, "", Interp::None, names, 0, help }
const Property kLayer[] = {
    L("id", UInt, id, 0.f, 0.f, "", 0, "Stable id (what addresses, tracks and the editor name)"),
    L("name", String, name, 0.f, 0.f, "", prop::kRequired, "Unique in the scene"),
    L("asset", String, asset, 0.f, 0.f, "", 0, "The asset placed"),
    L("seed", UInt, seed, 0.f, 0.f, "", 0, "Another seed, another layout; no other layer changes"),
    withOff(L("count", Int, count, 0.f, float(kMaxScatterInstances), "", 0, "An exact number of instances (instead of a density)"), -1.f, "from density"),
    L("density", Float, density, 0.f, 1e6f, "1/100 m²", 0, "Instances per 100 m² where the mask is 1"),
    L("density_mask", Path, densityMask, 0.f, 0.f, "", prop::kSkipIfEmpty, "Grey image over the terrain square; multiplies the density"),
    L("spacing", Float, spacing, 1e-3f, 1e4f, "m", 0, "Minimum distance between this layer's instances"),
    L("slope", Range, slope, 0.f, 90.f, "deg", 0, "Allowed terrain slope"),
    L("altitude", Range, altitude, -1e6f, 1e6f, "m", 0, "Allowed terrain height"),
    L("scale", Range, scale, 1e-3f, 1e3f, "", 0, "Uniform scale range"),
    L("scale_jitter", ScalarOrVec3, scaleJitter, 0.f, 0.95f, "", 0, "Extra per-axis scale factor 1 +- this"),
    L("align", Float, align, 0.f, 1.f, "", 0, "0: up is world +Y; 1: up is the terrain normal"),
    LE("rotation", rotation, kRotations, "yaw: a turn about the up axis; random: any orientation"),
    L("sink", Float, sink, 0.f, 1.f, "", 0, "Share of the instance's height pushed into the ground"),
    L("avoid_overlap", Bool, avoidOverlap, 0.f, 0.f, "", 0, "No footprint overlaps one placed before"),
    LE("poisson", poisson, kPoisson, "Candidate generator: tiles (parallel) or sweep (scenes up to version 3)"),
};
#undef L
#undef LE
const ScatterLayer kLayerDefaults{};
const PropertyTable kLayerTable{"layer", kLayer, &kLayerDefaults};

#define O(key, type, member, lo, hi, flags, unit, help) \
    Property { key, PropType::type, SCREE_FIELD(InstanceOverride, member), lo, hi, unit, Interp::Linear, {}, flags, help }
const Property kOverride[] = {
    Property{"id", PropType::UInt, SCREE_FIELD(InstanceOverride, id), 0.f, 0.f, "", Interp::None, {}, prop::kRequired, "The instance (candidate id)"},
    Property{"deleted", PropType::Bool, SCREE_FIELD(InstanceOverride, deleted), 0.f, 0.f, "", Interp::None, {}, prop::kSkipIfDefault,
             "Removed; regeneration keeps it removed"},
    Property{"painted", PropType::Bool, SCREE_FIELD(InstanceOverride, painted), 0.f, 0.f, "", Interp::None, {}, prop::kSkipIfDefault,
             "Painted: placed whatever the density; the other rules still hold"},
    Property{"ignore_rules", PropType::Bool, SCREE_FIELD(InstanceOverride, ignoreRules), 0.f, 0.f, "", Interp::None, {}, prop::kSkipIfDefault,
             "Painted with the rules off: no slope, altitude or overlap test"},
    O("position", OptVec3, position, -1e6f, 1e6f, prop::kSkipIfEmpty, "m", "World position (the instance is then pinned)"),
    O("rotation", OptVec3, rotation, -36000.f, 36000.f, prop::kSkipIfEmpty, "deg", "Degrees about X, then Y, then Z"),
    O("scale", OptVec3, scale, 1e-4f, 1e4f, prop::kSkipIfEmpty | prop::kScalarOk, "", "Scale (a number or per axis)"),
};
#undef O
const InstanceOverride kOverrideDefaults{};
const PropertyTable kOverrideTable{"override", kOverride, &kOverrideDefaults};
}  // namespace

const PropertyTable& layerProperties() { return kLayerTable; }
const PropertyTable& overrideProperties() { return kOverrideTable; }

bool isPlacementProperty(const Property& p) {
    const std::string_view n = p.name;
    return !(n == "id" || n == "name");  // the asset too: its size is the footprint, its shape the resting depth
}

const InstanceOverride* ScatterLayer::findOverride(uint32_t id) const {
    for (const InstanceOverride& o : overrides)
        if (o.id == id) return &o;
    return nullptr;
}

InstanceOverride& ScatterLayer::overrideFor(uint32_t id) {
    for (InstanceOverride& o : overrides)
        if (o.id == id) return o;
    InstanceOverride o;
    o.id = id;
    overrides.push_back(o);
    return overrides.back();
}

glm::mat4 ScatterInstance::matrix() const {
    glm::mat4 m = glm::mat4_cast(rotation);
    m[0] *= scale.x;
    m[1] *= scale.y;
    m[2] *= scale.z;
    m[3] = glm::vec4(position, 1.f);
    return m;
}

float boundingRadiusOf(const std::vector<glm::vec3>& positions) {
    float r2 = 0.f;
    for (const glm::vec3& p : positions) r2 = std::max(r2, glm::dot(p, p));
    return std::sqrt(r2);
}

std::vector<glm::vec3> supportPointsOf(const std::vector<glm::vec3>& positions, int directions) {
    // Directions on a Fibonacci sphere; keep each direction's extreme point once.
    std::vector<glm::vec3> out;
    if (positions.empty()) return out;
    std::vector<size_t> picked;
    for (int d = 0; d < directions; ++d) {
        float y = 1.f - 2.f * (float(d) + 0.5f) / float(directions);
        float r = std::sqrt(std::max(0.f, 1.f - y * y));
        float phi = float(d) * 2.39996323f;
        glm::vec3 dir(r * std::cos(phi), y, r * std::sin(phi));
        size_t best = 0;
        float bestDot = -1e30f;
        for (size_t i = 0; i < positions.size(); ++i)
            if (float v = glm::dot(positions[i], dir); v > bestDot) bestDot = v, best = i;
        if (std::find(picked.begin(), picked.end(), best) == picked.end()) picked.push_back(best);
    }
    std::sort(picked.begin(), picked.end());
    for (size_t i : picked) out.push_back(positions[i]);
    return out;
}

float sampleMask(const Image& mask, float size, float x, float z) {
    if (mask.empty()) return 1.f;
    float fx = std::clamp((x / size + 0.5f) * float(mask.width) - 0.5f, 0.f, float(mask.width - 1));
    float fy = std::clamp((z / size + 0.5f) * float(mask.height) - 0.5f, 0.f, float(mask.height - 1));
    int x0 = int(fx), y0 = int(fy);
    int x1 = std::min(x0 + 1, mask.width - 1), y1 = std::min(y0 + 1, mask.height - 1);
    float u = fx - float(x0), v = fy - float(y0);
    auto at = [&](int px, int py) { return mask.at(px, py)[0]; };
    return (at(x0, y0) * (1 - u) + at(x1, y0) * u) * (1 - v) + (at(x0, y1) * (1 - u) + at(x1, y1) * u) * v;
}

}  // namespace scree
