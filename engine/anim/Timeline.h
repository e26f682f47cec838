// The timeline (docs/ARCHITECTURE.md, "Edits" and "The world"): tracks that key any animatable property of the scene by its
// address, and play it back over time. Plain data, saved in the scene file ("timeline" block,
// scene format 5); anim/Curve.h turns a track's keys into values, the world (world/World.h)
// evaluates every track at a time t.
//
//   Track t;
//   t.target = "layers/1/deposit/coverage";
//   t.keys = {{0.f, 0.f}, {6.f, 0.5f}};          // bezier with automatic clamped tangents
//   t.spread = {SpreadField::Altitude, 3.f};      // the peaks first, the valley 3 s later
//   scene.timeline.tracks.push_back(t);
#pragma once
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/Property.h"

namespace scree {

// How a key goes to the next one. Stepped properties (enums, integers, the preset) are always
// Constant.
enum class KeyInterp : int { Constant, Linear, Bezier };
std::span<const EnumName> keyInterpNames();  // "constant", "linear", "bezier"

struct Key {
    float time = 0.f;   // seconds
    PropValue value;    // typed as the target property's values (core/Property.h)
    KeyInterp interp = KeyInterp::Bezier;  // from this key to the next
    // Bezier tangents as slopes: value units per second, per component (a direction: degrees per
    // second along its path). Absent: automatic and clamped (Blender's "auto clamped"), which
    // never overshoots between keys.
    std::optional<glm::vec3> inSlope, outSlope;
    uint32_t id = 0;    // stable in its track while the document is open (edits name keys by it); not saved
    bool operator==(const Key& o) const;  // the time, value, interpolation and tangents (not the id)
};

// Where each instance of a layer starts the layer's track: its time offset is a field's value in
// [0, 1] times the duration.
enum class SpreadField : int {
    None,       // every instance at once
    Random,     // from the layer's seed and the instance's id
    Altitude,   // the highest first (the snow line comes down from the peaks)
    Direction,  // along `vector` (x, z): the first side first (a front sweeping across)
    Point,      // by distance from `vector` (x, z): the nearest first
    Image,      // a grey image over the terrain: black first, white last
};
std::span<const EnumName> spreadFieldNames();  // "none", "random", "altitude", "direction", "point", "image"

struct Spread {
    SpreadField field = SpreadField::None;
    float duration = 0.f;        // seconds between the first instance and the last
    bool reverse = false;        // the last first
    glm::vec3 vector{1.f, 0.f, 0.f};  // Direction: the direction; Point: the point
    std::string image;           // Image: path, relative to the scene file
    bool operator==(const Spread&) const = default;
};

struct Track {
    std::string target;     // an animatable property's address: "layers/1/deposit/coverage"
    std::vector<Key> keys;  // strictly increasing times, at least one
    Spread spread;          // layers' deposit properties only
    bool operator==(const Track&) const = default;
};

struct Timeline {
    float duration = 10.f;  // seconds
    float fps = 24.f;       // frames per second (--frame N is at N / fps)
    glm::vec2 loop{0.f, 0.f};  // playback loop range in seconds; (0, 0): the whole duration
    float time = 0.f;       // the current time (the playhead): what a render without --time shows
    std::vector<Track> tracks;
    bool empty() const { return tracks.empty(); }
    bool operator==(const Timeline&) const = default;
};

constexpr size_t kMaxTracks = 4096;
constexpr size_t kMaxKeysPerTrack = 100000;

// The timeline block's own settings (duration, fps, loop, time) and a track's spread.
const PropertyTable& timelineProperties();
const PropertyTable& spreadProperties();

}  // namespace scree
