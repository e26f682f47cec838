#include "deposit/DepositJson.h"

#include "core/PropertyJson.h"

namespace scree {

void readDepositParams(JsonObject& obj, DepositParams& out, uint64_t* setMask) {
    readProperties(obj, depositProperties(), &out, setMask);
}

OrderedJson writeDepositParams(const DepositParams& p, uint64_t mask) {
    OrderedJson j = OrderedJson::object();
    writeProperties(j, depositProperties(), &p, mask);
    return j;
}

void readDepositOverride(JsonObject& obj, DepositOverride& out, JsonErrors& errs) {
    if (obj.string("preset", out.preset) && !validPresetName(out.preset))
        errs.fail(obj.pathOf("preset"), "\"" + out.preset.substr(0, 64) + "\" is not a preset name (1-64 of a-z, 0-9, _ and -)");
    readDepositParams(obj, out.values, &out.mask);
    obj.finish();
}

OrderedJson writeDepositOverride(const DepositOverride& o) {
    OrderedJson j = OrderedJson::object();
    if (!o.preset.empty()) j["preset"] = o.preset;
    writeProperties(j, depositProperties(), &o.values, o.mask);
    return j;
}

void readDepositVariation(JsonObject& o, DepositVariation& v) {
    readProperties(o, variationProperties(), &v);
    o.finish();
}

OrderedJson writeDepositVariation(const DepositVariation& v) {
    OrderedJson j = OrderedJson::object();
    writeProperties(j, variationProperties(), &v);
    return j;
}

}  // namespace scree
