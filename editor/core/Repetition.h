// How repeated a layer looks: one rock mesh placed thousands of times reads as copies where
// neighbours share what a viewer sees of it. The likeness of two rocks is a weighted sum of
// per-attribute likenesses, each exp(-(difference / tolerance)^2) in (0, 1]:
//
//   weight  attribute     difference                                        tolerance
//   0.30    orientation   the angle between the two rotations               30 deg
//   0.20    scale         the largest per-axis |ln(s_a / s_b)|               0.15 (about 15 %)
//   0.10    coverage      |c_a - c_b|                                        0.1
//   0.05    direction     the angle between the deposit directions           10 deg
//   0.10    colour        the largest channel difference of the deposit colours   0.1
//   0.25    texture       the deposit texture's offset (toroidal, tiles) x its rotation   0.2 tile, 25 deg
//
// times 0.25 when the two have different presets (another material). It is 1 for copies and
// never 0 (the mesh is the same). A rock's score is its largest likeness to one of its k nearest
// neighbours on the ground (the pair the eye catches); the layer's figure is the mean score.
// Decorrelate changes the worst offenders — their yaw about their own up axis and their deposit
// texture's offset and rotation, as override records (one undo step) — choosing, among twelve
// deterministic candidates, the one least like its neighbours. Placement (where and how big) is
// kept.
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
