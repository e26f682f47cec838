#include "core/Property.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <type_traits>

namespace scree {

const Property* PropertyTable::find(std::string_view name) const {
    for (const Property& p : properties)
        if (name == p.name) return &p;
    return nullptr;
}

int PropertyTable::indexOf(std::string_view name) const {
    const Property* p = find(name);
    return p ? int(p - properties.data()) : -1;
}

namespace {
template <class T>
constexpr bool kIsOptVec3 = std::is_same_v<std::remove_cvref_t<T>, std::optional<glm::vec3>>;

std::string number(double v) {
    char b[48];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}
std::string rangeText(float lo, float hi) { return "[" + number(lo) + ", " + number(hi) + "]"; }

// The stored C++ type of a property, as the PropValue alternative it converts to.
template <class Field>
PropValue toValue(const Field& f) {
    if constexpr (kIsOptVec3<Field>) {
        return f ? PropValue(*f) : PropValue(std::monostate{});
    } else {
        return PropValue(f);
    }
}

bool outside(float v, float lo, float hi) { return !(v >= lo && v <= hi); }
}  // namespace

PropValue getValue(const Property& p, const void* object) {
    return visitField(p, object, [](const auto& f) { return toValue(f); });
}

std::string typeName(PropType t) {
    switch (t) {
        case PropType::Bool: return "true or false";
        case PropType::Int: return "an integer";
        case PropType::UInt: return "an integer in [0, 4294967295]";
        case PropType::Float: return "a number";
        case PropType::Vec2:
        case PropType::Range: return "an array of 2 numbers";
        case PropType::Vec3:
        case PropType::Color:
        case PropType::Direction:
        case PropType::OptVec3: return "an array of 3 numbers";
        case PropType::ScalarOrVec3: return "a number or an array of 3 numbers";
        case PropType::Enum: return "a name";
        case PropType::String:
        case PropType::Path: return "a string";
    }
    return "a value";
}

std::string enumChoices(const Property& p) {
    std::string out;
    if (p.enums.size() == 2) return "\"" + std::string(p.enums[0].name) + "\" or \"" + p.enums[1].name + "\"";
    for (const EnumName& e : p.enums) out += (out.empty() ? "one of \"" : ", \"") + std::string(e.name) + "\"";
    return out;
}

const char* enumName(const Property& p, int value) {
    for (const EnumName& e : p.enums)
        if (e.value == value) return e.name;
    return nullptr;
}

std::string formatValue(const PropValue& v) {
    struct F {
        std::string operator()(std::monostate) const { return "(not set)"; }
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(int i) const { return std::to_string(i); }
        std::string operator()(uint32_t u) const { return std::to_string(u); }
        std::string operator()(float f) const { return number(f); }
        std::string operator()(glm::vec2 x) const { return "[" + number(x.x) + ", " + number(x.y) + "]"; }
        std::string operator()(glm::vec3 x) const { return "[" + number(x.x) + ", " + number(x.y) + ", " + number(x.z) + "]"; }
        std::string operator()(const std::string& s) const { return "\"" + s.substr(0, 64) + "\""; }
    };
    return std::visit(F{}, v);
}

Status checkValue(const Property& p, const PropValue& v) {
    auto wrongType = [&]() -> Status { return makeError("expected " + typeName(p.type) + ", got " + formatValue(v)); };
    auto range = [&](float x) -> Status {
        if (!std::isfinite(x)) return makeError("not a finite number");
        if (outside(x, p.lo, p.hi))
            return makeError("value " + number(x) + " is outside the allowed range " + rangeText(p.lo, p.hi));
        return okStatus();
    };
    switch (p.type) {
        case PropType::Bool: return std::holds_alternative<bool>(v) ? okStatus() : wrongType();
        case PropType::Int: {
            if (!std::holds_alternative<int>(v)) return wrongType();
            const int i = std::get<int>(v);
            if (double(i) < double(p.lo) || double(i) > double(p.hi))
                return makeError("value " + std::to_string(i) + " is outside the allowed range " + rangeText(p.lo, p.hi));
            return okStatus();
        }
        case PropType::UInt: return std::holds_alternative<uint32_t>(v) ? okStatus() : wrongType();
        case PropType::Float: return std::holds_alternative<float>(v) ? range(std::get<float>(v)) : wrongType();
        case PropType::Vec2:
        case PropType::Range: {
            if (!std::holds_alternative<glm::vec2>(v)) return wrongType();
            const glm::vec2 x = std::get<glm::vec2>(v);
            for (int k = 0; k < 2; ++k)
                if (Status s = range(x[k]); !s) return s;
            if (p.type == PropType::Range && x.x > x.y) return makeError("minimum is above maximum");
            return okStatus();
        }
        case PropType::Vec3:
        case PropType::Color:
        case PropType::Direction:
        case PropType::ScalarOrVec3:
        case PropType::OptVec3: {
            if (p.type == PropType::OptVec3 && std::holds_alternative<std::monostate>(v)) return okStatus();
            if (!std::holds_alternative<glm::vec3>(v)) return wrongType();
            const glm::vec3 x = std::get<glm::vec3>(v);
            for (int k = 0; k < 3; ++k)
                if (Status s = range(x[k]); !s) return s;
            if (p.type == PropType::Direction && std::sqrt(x.x * x.x + x.y * x.y + x.z * x.z) < 1e-6f)
                return makeError("direction must not be the zero vector");
            return okStatus();
        }
        case PropType::Enum: {
            if (!std::holds_alternative<int>(v)) return wrongType();
            if (!enumName(p, std::get<int>(v))) return makeError("expected " + enumChoices(p) + ", got " + formatValue(v));
            return okStatus();
        }
        case PropType::String: return std::holds_alternative<std::string>(v) ? okStatus() : wrongType();
        case PropType::Path:
            if (!std::holds_alternative<std::string>(v)) return wrongType();
            if (std::get<std::string>(v).empty()) return makeError("path must not be empty");
            return okStatus();
    }
    return wrongType();
}

Status setValue(const Property& p, void* object, const PropValue& v) {
    if (Status s = checkValue(p, v); !s) return s;
    visitField(p, object, [&](auto& f) {
        using T = std::remove_cvref_t<decltype(f)>;
        if constexpr (kIsOptVec3<T>) {
            if (std::holds_alternative<std::monostate>(v)) f.reset();
            else f = std::get<glm::vec3>(v);
        } else {
            f = std::get<T>(v);
        }
    });
    return okStatus();
}

bool sameValue(const PropValue& a, const PropValue& b) {
    if (a.index() != b.index()) return false;
    // Bit-exact: -0 and 0 differ, a NaN equals itself (undo must restore the very bits).
    return std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            const T& y = std::get<T>(b);
            if constexpr (std::is_same_v<T, std::monostate>) return true;
            else if constexpr (std::is_same_v<T, std::string>) return x == y;
            else return std::memcmp(&x, &y, sizeof(T)) == 0;
        },
        a);
}

bool isDefault(const Property& p, const PropertyTable& t, const void* object) {
    return sameValue(getValue(p, object), getValue(p, t.defaults));
}

void copyProperties(const PropertyTable& table, const void* from, void* to) {
    for (const Property& p : table.properties)
        visitField(p, to, [&](auto& dst) {
            using T = std::remove_cvref_t<decltype(dst)>;
            dst = *static_cast<const T*>(p.field(const_cast<void*>(from)));
        });
}

std::string propertyLabel(const Property& p) {
    if (p.label) return p.label;
    std::string out;
    for (const char* c = p.name; *c; ++c) out += *c == '_' ? ' ' : *c;
    if (!out.empty() && out[0] >= 'a' && out[0] <= 'z') out[0] = char(out[0] - 'a' + 'A');
    return out;
}

}  // namespace scree
