// The editor's brushes: paint rocks of a layer onto the terrain, erase them, and paint a deposit
// (a coverage offset, or a preset) onto the rocks under the brush. A stroke is a series of dabs
// along the cursor's path on the ground; each dab returns the edit that brings the rocks under
// it to the stroke's state, and the editor records the whole stroke as one undo step.
//
// Painting picks among the layer's own Poisson candidates (so the layer's spacing holds between
// painted rocks too, and ids stay stable): candidate k is painted where its acceptance number
// (the one the density rule draws, scatter/Scatter.h) is under strength x falloff / (candidates
// per 100 m²). A stroke with strength S therefore brings the ground it covers to S rocks per
// 100 m² (where the candidates allow), and going over the same ground again adds nothing. A
// painted rock is marked by id in the layer's overrides ("painted"), so regeneration keeps it;
// the slope, altitude and no-overlap rules still decide, unless "ignore rules" is on. Erasing
// marks rocks deleted by id.
//
//   BrushStroke stroke(BrushTool::Paint, layerId, settings);
//   doc.applyGrouped(stroke.dabs(doc.world(), {{x, z}, ...}), "Paint rocks");  // per frame, then doc.seal()
#pragma once
#include <cstdint>
#include <glm/vec2.hpp>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "scene/Edit.h"
#include "world/World.h"

namespace scree::editor {

enum class BrushTool { Paint, Erase, Deposit };
enum class DepositBrushMode { Coverage, Preset };

struct BrushSettings {
    float radius = 4.f;      // m
    float strength = 10.f;   // paint: rocks per 100 m² at the centre
    float eraseShare = 1.f;  // erase: the share of the rocks under the brush removed (0-1)
    float falloff = 0.5f;    // 0: a hard edge; 1: the weight falls from the centre to the rim
    bool ignoreRules = false;// paint: skip the slope, altitude and no-overlap rules
    DepositBrushMode depositMode = DepositBrushMode::Coverage;
    float coverage = 0.25f;  // deposit: the coverage offset at the centre (negative removes)
    std::string preset;      // deposit, preset mode
};

// The brush's weight at `distance` from its centre: 1 inside (1 - falloff) x radius, then a
// smoothstep down to 0 at the rim.
float brushWeight(const BrushSettings& s, float distance);

class BrushStroke {
public:
    BrushStroke(BrushTool tool, uint32_t layer, BrushSettings settings);
    // The edit of one dab centred at ground point (x, z); an empty batch when nothing changes.
    Edit dab(const World& w, glm::vec2 centre);
    // The dabs of one frame as one edit, so the world re-thins once: each dab sees the world and
    // the rocks the earlier dabs of the same edit paint or erase.
    Edit dabs(const World& w, const std::vector<glm::vec2>& centres);
    BrushTool tool() const { return mTool; }
    uint32_t layer() const { return mLayer; }
    const BrushSettings& settings() const { return mS; }

private:
    struct Pending {  // what the earlier dabs of one edit did
        size_t inserted = 0;                 // override records inserted
        std::vector<glm::vec3> footprints;   // painted rocks (x, z, radius)
        std::set<uint32_t> ids;              // candidates painted or erased
    };
    void dabInto(const World& w, glm::vec2 centre, std::vector<Edit>& edits, Pending& pending);
    BrushTool mTool;
    uint32_t mLayer;
    BrushSettings mS;
    std::map<uint32_t, float> mWeight;  // candidate -> the largest weight the stroke gave it
    std::map<uint32_t, float> mStart;   // deposit: the coverage a rock had when the stroke reached it
};

// The rule a placed rock of a layer breaks, one line each ("layers/1/instances/40: slope 41.2 deg
// outside [0, 35]"); empty when every rule holds. Pinned (moved) rocks and rocks painted with the
// rules off are exempt, as the scatter exempts them.
std::vector<std::string> ruleViolations(const World& w, uint32_t layer);

// How many rocks a layer places now.
size_t layerRockCount(const World& w, uint32_t layer);

}  // namespace scree::editor
