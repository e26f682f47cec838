// The timeline panel's operations, as pure functions of the scene's timeline (anim/Timeline.h):
// each returns the new timeline (keys keep their ids), and timelineEdit() turns the difference
// into per-key edits (scene/Edit.h: insert, erase, set a key by its id; a spread; the settings),
// which the editor applies as one undoable step (a key drag merges into one step). And playback: the playhead's next time from the wall clock,
// quantised to the scene's frames (a slow frame drops frames rather than slowing time).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "anim/Timeline.h"
#include "scene/Address.h"
#include "scene/Edit.h"
#include "scene/Scene.h"

namespace scree::editor {

// What makes `before` into `after`, key by key (matched by id; a key without one is inserted):
// erased keys and tracks, then set keys, spreads and settings, then inserted keys and tracks.
// An empty batch when they are the same.
Edit timelineEdit(const Timeline& before, const Timeline& after, const std::string& label);

struct KeyRef {
    size_t track = 0, key = 0;
    auto operator<=>(const KeyRef&) const = default;
};

// The track on `target` (its canonical address text); -1 when none.
int trackIndex(const Timeline& t, const std::string& target);
// The key of track `track` within half a frame of `time`; -1 when none.
int keyNear(const Timeline& t, size_t track, float time);
// `value` keyed on `target` at `time` (a new track when it has none; the key within half a
// frame of `time` replaced, keeping its interpolation and slopes). Stepped properties get
// constant keys.
Timeline withKey(const Timeline& t, const Scene& scene, const std::string& target, float time, const PropValue& value);
// A key at `time` with the value the track's curve has there, the curve's shape kept (as
// Blender and Sequencer key a curve): the key takes the interpolation of the segment it splits;
// in a Bezier segment its tangent is the curve's slope there and its neighbours' tangents are
// pinned to what they were. A track without keys yet: withKey() with `fallback`.
Timeline withKeyOnCurve(const Timeline& t, const Scene& scene, const std::string& target, float time);
// The keys removed; a track left without keys goes too.
Timeline withoutKeys(const Timeline& t, const std::vector<KeyRef>& keys);
// The keys moved by `dt` seconds (snapped to whole frames unless `snap` is false), kept inside
// [0, duration]. A key that lands on another key of its track replaces it. `moved` receives
// where the keys went (for the panel's selection).
Timeline movedKeys(const Timeline& t, const std::vector<KeyRef>& keys, float dt, bool snap, std::vector<KeyRef>* moved = nullptr);
// A numeric key's value changed by `delta` on component `comp` (the curve view's vertical drag).
Timeline withKeyValue(const Timeline& t, KeyRef key, const PropValue& value);
Timeline withInterp(const Timeline& t, const std::vector<KeyRef>& keys, KeyInterp interp, const Scene& scene);
// The Bezier slopes of a key (value units per second, the first component; others keep theirs);
// nullopt returns them to automatic.
Timeline withSlopes(const Timeline& t, KeyRef key, std::optional<float> in, std::optional<float> out);

// The tracks that belong to the selection: those on a selected object's properties (and, for a
// scattered rock, on its layer's); all of them when `all` is set or nothing is selected.
std::vector<size_t> tracksOf(const Timeline& t, const std::vector<Address>& selection, bool all);

// A short label for a track: "stones · coverage", "sun · direction".
std::string trackLabel(const Scene& scene, const Track& track);

struct Playback {
    bool playing = false;
    bool loop = true;
    float speed = 1.f;
};
// The playhead after `dt` seconds of wall clock at `time`: moved by dt x speed, wrapped inside
// the loop range (the timeline's loop, or [0, duration]) when looping, else stopped at its end
// (playing becomes false); then quantised down to a whole frame. `exact` receives the
// unquantised time (what the next call starts from, so frames are dropped, not slowed).
float advancePlayhead(Playback& p, const Timeline& t, double exact, double dt, double* exactOut);
float snapToFrame(const Timeline& t, float time);

// The part of the timeline the ruler shows, in seconds. An empty view (t1 <= t0) is the whole
// duration. Zooming keeps the time under the cursor where it is; neither zoom nor pan leaves
// [0, duration], and the view never gets narrower than two frames.
struct TimeView {
    float t0 = 0.f, t1 = 0.f;
    bool operator==(const TimeView&) const = default;
};
TimeView resolvedView(TimeView v, const Timeline& t);                          // clamped, never empty
TimeView zoomedView(TimeView v, const Timeline& t, float anchor, float factor);  // factor < 1: in
TimeView pannedView(TimeView v, const Timeline& t, float seconds);

}  // namespace scree::editor
