// The scene's "timeline" block (format 5) read and written through the property tables; internal
// to the scene's .cpp files (it includes nlohmann-json through core/Json.h).
//
//   "timeline": {"duration": 8, "fps": 24, "time": 8,
//     "tracks": [{"target": "layers/1/deposit/coverage",
//                 "keys": [{"t": 0, "value": 0}, {"t": 6, "value": 0.5, "interp": "linear"}],
//                 "spread": {"field": "altitude", "duration": 3}}]}
#pragma once
#include "anim/Timeline.h"
#include "core/Json.h"
#include "scene/Scene.h"

namespace scree {

// Reads the block into s.timeline; call after the rest of the scene is read (targets are
// checked against its layers, instances and cameras). Errors go to `errs` with a JSON path.
void readTimeline(JsonObject& root, Scene& s, JsonErrors& errs);
OrderedJson writeTimeline(const Timeline& t, const Scene& s);
// A track's rules, as the reader has them (the per-key edits check the tracks they touch): its
// target, its keys (strictly increasing times, values of the target's type and range, constant
// keys without tangents on stepped properties) and its spread. The message names the target.
Status checkTrack(const Track& track, const Scene& s);

}  // namespace scree
