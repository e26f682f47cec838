// How repeated a layer looks: one rock mesh placed thousands of times reads as copies where
// neighbours share what a viewer sees of it. For each rock, its similarity to each of its k
// nearest neighbours (on the ground) is the product of per-attribute likenesses, each
// exp(-(difference / tolerance)^2) in (0, 1]:
//
//   orientation   the angle between the two rotations          tolerance 20 deg
//   scale         the largest per-axis |ln(s_a / s_b)|          0.12 (about 12 %)
//   coverage      |c_a - c_b|                                   0.08
//   direction     the angle between the deposit directions      8 deg
//   colour        the largest channel difference of the deposit colours   0.08
//   texture       the deposit texture's offset (toroidal, tiles) and rotation   0.12 tile, 15 deg
//   preset        the same preset, or 0 (another material does not look alike)
//
// so two rocks look alike only when every one of these is alike. A rock's score is its largest
// similarity to a neighbour (the pair the eye catches); the layer's figure is the mean score, 0
// (every rock unlike its neighbours) to 1 (copies side by side). Decorrelate changes the worst
// offenders — their yaw about their own up axis and their deposit texture's offset and
// rotation, as override records (one undo step) — choosing, among a few deterministic
// candidates, the one least like its neighbours. Placement (where and how big) is kept.
#pragma once
#include <cstdint>
#include <vector>

#include "scene/Edit.h"
#include "world/World.h"

namespace scree::editor {

struct RepetitionReport {
    std::vector<float> score;  // per rock of the layer, in its row order
    float figure = 0.f;        // the mean score
    float worstShare = 0.f;    // the share of rocks scoring over 0.5
    size_t rocks = 0;
};

constexpr int kRepetitionNeighbours = 6;

RepetitionReport measureRepetition(const World& w, uint32_t layer, int neighbours = kRepetitionNeighbours);

// The edit that decorrelates the rocks of `layer` whose score is among the worst `share` (0-1)
// or over `threshold`; `changed` receives how many rocks it touches.
Edit decorrelate(const World& w, uint32_t layer, float share = 0.25f, float threshold = 0.5f, size_t* changed = nullptr);

}  // namespace scree::editor
