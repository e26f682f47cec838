// The one composition of an object's deposit parameters (docs/ARCHITECTURE.md, "Deposit
// resolution"). The scene's helpers (Scene::instanceDeposit, ...), the world's instance table
// and the inspector's inherited values all go through resolveDeposit():
//
//   the preset's parameters (+ the preset's terrain block, for the terrain)
//     <- the scene's "deposit"  <- the terrain's or the layer's "deposit"
//     <- [layer level: a spread track's value for this rock]
//     <- the layer's variation (scattered instances)  <- the instance's own "deposit"
//     <- [own level: the instance's own keys]
//
// The last preset named along the chain wins. The document-level tracks are already written into
// the scene the chain reads (World::evaluated()); the two bracketed levels are the world's
// animation hooks. The world keeps the first three steps per layer (`base`), since every rock of
// a layer shares them.
//
//   DepositChain c{.block = &layer.deposit, .draw = &draw, .own = own};
//   ResolvedDeposit r = resolveDeposit(scene, presets, c);
#pragma once
#include <string>

#include "scene/Scene.h"

namespace scree {

struct DepositChain {
    const DepositOverride* block = nullptr;  // the terrain's or the layer's "deposit"
    bool terrain = false;                    // the preset's terrain block applies
    // Preset -> scene -> block, resolved before (the world's cache of a layer's base); used unless
    // `own` names a preset of its own.
    const ResolvedDeposit* base = nullptr;
    // The animation hooks: after the base (a spread track's value for this rock), and after the
    // instance's own override (its own keys). `context` is passed to both.
    void (*layerLevel)(const void* context, DepositParams& p) = nullptr;
    void (*ownLevel)(const void* context, DepositParams& p) = nullptr;
    const void* context = nullptr;
    const VariationDraw* draw = nullptr;     // the layer's variation for this rock
    const DepositOverride* own = nullptr;    // the instance's own "deposit"
};

ResolvedDeposit resolveDeposit(const Scene& scene, const PresetLibrary& lib, const DepositChain& chain);

// The preset name the chain ends with (the scene's, else the block's, else the instance's own).
std::string presetFor(const Scene& scene, const DepositOverride* block, const DepositOverride* own);

}  // namespace scree
