// JSON forms of the deposit blocks (internal to the engine's .cpp files: it includes
// nlohmann-json through core/Json.h). Driven by depositProperties() and variationProperties().
#pragma once
#include "core/Json.h"
#include "deposit/DepositParams.h"

namespace scree {

// Every parameter present in `obj` (all optional) into `out`; bits set in *setMask.
void readDepositParams(JsonObject& obj, DepositParams& out, uint64_t* setMask);
// The parameters selected by `mask` (all when ~0).
OrderedJson writeDepositParams(const DepositParams& p, uint64_t mask = ~0ull);
// An override object: "preset" (a name) plus any parameters; finishes `obj` (unknown keys fail).
void readDepositOverride(JsonObject& obj, DepositOverride& out, JsonErrors& errs);
OrderedJson writeDepositOverride(const DepositOverride& o);
void readDepositVariation(JsonObject& obj, DepositVariation& out);
OrderedJson writeDepositVariation(const DepositVariation& v);

}  // namespace scree
