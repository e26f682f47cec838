// The world's compiled timeline (private to world/*.cpp): each track's curve and where its value
// goes, and for spread tracks each instance's time offset. A track's reach is its target's Scope
// (scene/Kinds.h): the same rows an edit of that property would touch.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "anim/Curve.h"
#include "asset/Image.h"
#include "world/World.h"

namespace scree {

// Which row fields a deposit block's property changes, and a layer's variation amount.
uint64_t depositRowFields(const Address& a);
uint64_t variationRowFields(const std::string& property);
// The fields a change of `a` gives the rows it touches (by its block's scope).
uint64_t rowFieldsOf(const Address& a);

// One compiled track.
struct AnimationTrack {
    // Where a track's value is applied: written into the evaluated document (most), or per rock
    // at the layer's level (a spread track) or at the rock's own level (a scattered rock's keys).
    enum class Level : uint8_t { Document, Spread, Scattered };
    std::string target;                  // the track's target text
    Address address;
    const Property* property = nullptr;  // null: a deposit block's preset name
    Scope scope = Scope::None;           // what its value touches
    Curve curve;
    Level level = Level::Document;
    int param = -1;           // deposit parameter index (Spread, Scattered); -1: the preset
    size_t layer = 0;         // Layer and scattered scopes: the layer's index
    uint64_t fields = 0;      // the row fields it changes
    Spread spread;
    std::shared_ptr<const Image> image;  // Spread over an image
    std::vector<float> offsets;          // Spread: seconds, per row of the layer
};

struct World::Animation {
    using Compiled = AnimationTrack;
    using Level = AnimationTrack::Level;
    std::vector<Compiled> tracks;
    std::unordered_map<std::string, int> byTarget;  // track target -> index in `tracks`
    std::vector<std::vector<int>> spreadByLayer;    // per layer: its Spread tracks
    std::vector<char> layerHasOwn;                  // per layer: a Scattered track names one of its instances
    std::unordered_map<uint64_t, std::vector<int>> own;  // (layer index << 32 | candidate) -> Scattered tracks
    // What evaluating touches.
    bool allRows = false, terrainRow = false;
    uint64_t allFields = 0, terrainFields = 0;
    std::vector<char> layerBase, layerDraws;      // per layer: refresh its base / its variation draws
    std::vector<uint64_t> layerFields;            // per layer: its rows' fields (0: not animated)
    std::vector<std::pair<size_t, uint64_t>> placed;  // (instance index, fields)
    std::vector<std::pair<Address, uint64_t>> scattered;  // scattered instances with tracks
    bool sun = false, sky = false, cameras = false, render = false;
};

}  // namespace scree
