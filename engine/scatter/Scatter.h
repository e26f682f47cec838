// Scatter layers: rule-based placement of many instances of an asset on the terrain.
//
// Each layer first draws a Poisson-disk candidate set over the terrain square that depends only
// on the layer's seed and spacing (and its generator, below). Candidate k is instance id k. The
// rules then *thin* that set: slope range, altitude range, density (instances per 100 m², or an
// exact count) times an optional density mask, and no overlap with instances already placed
// (earlier layers first, bounding radius x scale, on the ground plane). Every random attribute of
// instance k (acceptance, scale, yaw, orientation) comes from its own generator seeded with
// (layer seed, k), so changing a rule, a density or another layer never moves an instance: it can
// only add or remove instances. Overrides (moved, deleted, re-tuned) are stored by id in the layer
// and re-applied after every regeneration.
//
// Work is spread over TBB's threads (candidates per tile, rules per candidate); the result is
// bit-identical whatever the number of threads.
//
//   ScatterInput in{.terrain = &field, .assetRadius = 0.8f, .supportPoints = pts};
//   Result<ScatterResult> r = scatterLayers(scene.layers, in);
//   for (const ScatterInstance& s : r->instances) draw(s.matrix());
#pragma once
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "asset/Image.h"
#include "core/Property.h"
#include "core/Result.h"
#include "deposit/DepositParams.h"
#include "terrain/Heightfield.h"

namespace scree {

constexpr size_t kMaxScatterCandidates = size_t(8) << 20;  // per layer: ~8.4 M Poisson points
constexpr size_t kMaxScatterInstances = size_t(4) << 20;   // all layers together
constexpr size_t kMaxScatterLayers = 64;
constexpr size_t kMaxLayerOverrides = 32767;  // per layer (the index is stored in 16 bits)

enum class RotationMode : int { Yaw, Random };  // Yaw: about the (aligned) up axis; Random: any orientation

// How a layer's Poisson candidates are generated. Sweep: one front over the whole square, one
// thread (scenes up to version 3 were laid out with it: their candidate ids, and so their
// overrides, depend on it). Tiles: independent tiles filled in four interleaved passes, in
// parallel; the default for new layers.
enum class PoissonMode : int { Sweep, Tiles };

// A per-instance edit, kept by id and re-applied after each regeneration of its layer.
struct InstanceOverride {
    uint32_t id = 0;
    bool deleted = false;
    // Painted with the editor's brush: placed even where the density (and its mask) would not
    // place it; the slope, altitude and no-overlap rules still apply unless ignoreRules is set.
    // (Its position is the candidate's: the layer's spacing holds between painted rocks too.)
    bool painted = false;
    bool ignoreRules = false;
    std::optional<glm::vec3> position;  // world position (replaces the generated one)
    std::optional<glm::vec3> rotation;  // degrees, about X then Y then Z (like explicit instances)
    std::optional<glm::vec3> scale;
    DepositOverride deposit;            // on top of the layer's parameters
    bool operator==(const InstanceOverride&) const = default;
    bool empty() const { return !deleted && !painted && !ignoreRules && !position && !rotation && !scale && deposit.empty(); }
};

struct ScatterLayer {
    uint32_t id = 0;                // stable, unique in the scene: what addresses name (layers/<id>)
    std::string name;               // unique in the scene
    std::string asset = "rock";     // the asset it places (one asset per scene in this version)
    uint32_t seed = 1;
    float density = 1.f;            // instances per 100 m² where the mask is 1 (when count < 0)
    int count = -1;                 // exact number of instances instead of a density (>= 0)
    std::string densityMask;        // grey image over the terrain square (row 0 at -Z); empty: 1
    float spacing = 1.f;            // minimum distance between instance centres of this layer, m
    glm::vec2 slope{0.f, 90.f};     // allowed terrain slope, degrees
    glm::vec2 altitude{-1e6f, 1e6f};// allowed terrain height, m
    glm::vec2 scale{1.f, 1.f};      // uniform scale range
    glm::vec3 scaleJitter{0.f};     // extra per-axis relative jitter: x *= 1 + j.x * u, u in [-1, 1]
    float align = 0.f;              // 0: up is world +Y, 1: up is the terrain normal
    RotationMode rotation = RotationMode::Yaw;
    float sink = 0.f;               // fraction of the instance's height pushed below the ground
    bool avoidOverlap = true;       // refuse instances whose footprint overlaps an earlier one
    PoissonMode poisson = PoissonMode::Tiles;
    DepositOverride deposit;        // on top of the scene's deposit defaults (and its preset)
    DepositVariation variation;     // per-instance jitter of the deposit, from (seed, id)
    std::vector<InstanceOverride> overrides;

    const InstanceOverride* findOverride(uint32_t id) const;
    InstanceOverride& overrideFor(uint32_t id);  // finds or appends
    bool operator==(const ScatterLayer&) const = default;
};

// The rules and settings of a layer (addresses layers/<id>/<name>); its deposit and variation
// blocks have their own tables, and an override's fields are overrideProperties().
const PropertyTable& layerProperties();
const PropertyTable& overrideProperties();
// Whether a property of layerProperties() decides where instances go (a change re-thins the layer).
bool isPlacementProperty(const Property& p);

// One placed instance. 48 bytes; the world matrix is rebuilt on demand.
struct ScatterInstance {
    glm::vec3 position{0.f};
    glm::quat rotation{1.f, 0.f, 0.f, 0.f};
    glm::vec3 scale{1.f};
    uint32_t id = 0;         // candidate index in its layer: stable across regenerations
    uint16_t layer = 0;      // index into the scene's layers
    int16_t overrideIndex = -1;  // into the layer's overrides, -1 when none
    glm::mat4 matrix() const;
};
static_assert(sizeof(ScatterInstance) == 48);

struct ScatterLayerStats {
    size_t candidates = 0, rejectedSlope = 0, rejectedAltitude = 0, rejectedDensity = 0, rejectedOverlap = 0;
    size_t placed = 0, deleted = 0;
    size_t painted = 0;  // of the placed, painted with the brush
    bool saturated = false;  // the density asked for more than the spacing allows
    bool operator==(const ScatterLayerStats&) const = default;
};

struct ScatterResult {
    std::vector<ScatterInstance> instances;  // layer by layer, each in id order
    std::vector<ScatterLayerStats> stats;    // per layer
    std::vector<size_t> layerBegin;          // per layer + 1: layer i is [layerBegin[i], layerBegin[i+1])
    std::vector<glm::vec3> footprints;       // per instance: (x, z, radius) as the no-overlap rule saw it
};

// Poisson candidates kept between scatter runs: they depend only on (seed, spacing, terrain
// size, generator), so re-scattering after a rule, density, mask or scale edit skips their
// generation. A run drops the entries its layers no longer use.
struct ScatterCache {
    struct Key {
        uint32_t seed;
        float spacing, size;
        int mode;
        auto operator<=>(const Key&) const = default;
    };
    std::map<Key, std::vector<glm::vec2>> candidates;
    // Per layer index: what a re-thin of that layer computed that no override changes — each
    // candidate's verdict under the layer's rules, the passing candidates in the order the
    // no-overlap rule sees them, their footprints and resting transforms. Kept by re-thins after an
    // edit (rescatterFrom with laterUnchanged), so that an override edit (a brush dab paints,
    // erases or moves rocks) only replays the no-overlap rule: the same result, bit for bit, as a
    // placement from scratch, which builds the same plan and throws it away. A plan is used only
    // while its layer's rules, terrain, mask and asset shape are the ones it was made from (the
    // owner keeps the terrain and masks alive, or clears the plans, so their addresses are unique).
    struct LayerPlan;
    std::map<size_t, std::shared_ptr<LayerPlan>> plans;
};

struct ScatterInput {
    ScatterCache* cache = nullptr;          // optional
    const Heightfield* terrain = nullptr;
    float assetRadius = 1.f;                // bounding-sphere radius of the asset about its origin
    std::vector<glm::vec3> supportPoints;   // a few extreme points of the asset (see supportPointsOf)
    std::vector<const Image*> masks;        // per layer; null: no mask
    // Per layer: the radius and support points of the asset it places (a level with several
    // assets); empty: assetRadius and supportPoints for every layer.
    struct Shape {
        float radius = 1.f;
        std::vector<glm::vec3> supportPoints;
    };
    std::vector<Shape> layerShapes;
    float radiusOf(size_t layer) const { return layer < layerShapes.size() ? layerShapes[layer].radius : assetRadius; }
    const std::vector<glm::vec3>& supportOf(size_t layer) const {
        return layer < layerShapes.size() ? layerShapes[layer].supportPoints : supportPoints;
    }
};

// A few dozen points of the mesh that are extreme along fixed directions: enough to find how far
// a rotated, scaled instance reaches below its origin, cheaply.
std::vector<glm::vec3> supportPointsOf(const std::vector<glm::vec3>& positions, int directions = 64);
float boundingRadiusOf(const std::vector<glm::vec3>& positions);

// The Poisson-disk candidates of a square [-size/2, size/2]² (Bridson 2007, in Roberts' 2019
// form: each active point is visited once and tries k candidates at distance r(1+eps), evenly
// spaced from a random start angle). k = 10 gives ~0.83 points per r² with no hole wider than
// ~1.03 r. Deterministic in (seed, spacing, size, mode), whatever the number of threads.
Result<std::vector<glm::vec2>> poissonDisk(float size, float spacing, uint32_t seed, PoissonMode mode = PoissonMode::Sweep, int k = 10);

// Validates the layers (ranges, masks present) and places every layer in order.
Result<ScatterResult> scatterLayers(const std::vector<ScatterLayer>& layers, const ScatterInput& in);

// After an edit of layer `first`: layers before it keep their instances in `result`; layer `first`
// is re-thinned (from the cache's candidates), and a later layer only when an earlier layer's
// footprints changed and it avoids overlap. After a change of the layer list at `first` (added,
// removed, moved), pass laterUnchanged = false: every layer from `first` on is placed again. The
// result equals scatterLayers() from scratch. `changed` receives, per layer, whether its instances
// changed.
Status rescatterFrom(const std::vector<ScatterLayer>& layers, const ScatterInput& in, size_t first, ScatterResult& result,
                     std::vector<bool>* changed = nullptr, bool laterUnchanged = true);

// Candidate `id`'s acceptance number in [0, 1): the density rule places it when this is under
// density / (candidates per 100 m²) x mask. The editor's brush uses the same number, so painting
// to a density adds exactly the candidates the layer would place at that density.
float candidateAcceptance(const ScatterLayer& layer, uint32_t id);
// The radius of candidate `id`'s footprint (its generated scale, or the override's), as the
// no-overlap rule sees it.
float candidateFootprint(const ScatterLayer& layer, uint32_t id, float assetRadius);

// Bilinear lookup of a density mask at world (x, z) over a terrain square of side `size`.
float sampleMask(const Image& mask, float size, float x, float z);

}  // namespace scree
