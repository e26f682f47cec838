// JSON reading and writing driven by property tables (core/Property.h). Internal to the engine's
// .cpp files, like core/Json.h: public headers never include nlohmann-json.
//
//   JsonObject o(doc, "$.sun", errs);
//   readProperties(o, sunProperties(), &scene.sun);   // types, ranges, enums, unknown keys
//   o.finish();
//   OrderedJson j = OrderedJson::object();
//   writeProperties(j, sunProperties(), &scene.sun);
#pragma once
#include <cstdint>

#include "core/Json.h"
#include "core/Property.h"

namespace scree {

// Reads one property when its key is present (an error when it is required and missing); false
// when absent or invalid (the error is in the JsonObject's JsonErrors).
bool readProperty(JsonObject& obj, const Property& p, void* object);
// Every property of `table` whose bit is set in `only`; bit i of *setMask is set for each one read.
void readProperties(JsonObject& obj, const PropertyTable& table, void* object, uint64_t* setMask = nullptr, uint64_t only = ~0ull);

// The value as JSON (vectors as arrays, enums by name, a uniform ScalarOrVec3 as one number).
OrderedJson propertyJson(const Property& p, const void* object);
// Writes the properties whose bit is set in `mask`, honouring kSkipIfDefault and kSkipIfEmpty.
void writeProperties(OrderedJson& j, const PropertyTable& table, const void* object, uint64_t mask = ~0ull);

}  // namespace scree
