// The property table: every editable field of the scene's plain-data structs is described once —
// its JSON name, type, range or enum, unit, whether it can be animated and how it interpolates —
// and reading, writing, validation, addresses, undo, the inspector and the timeline all go
// through that description (docs/ARCHITECTURE.md, "Property tables"). A new parameter is one row in its struct's table.
//
//   const PropertyTable& t = sunProperties();
//   const Property* p = t.find("intensity");
//   PropValue v = getValue(*p, &scene.sun);             // 3.0f
//   Status ok = setValue(*p, &scene.sun, PropValue(2.5f)); // range-checked
//   visitField(*p, &scene.sun, [](auto& field) { ... }); // the one switch over types
#pragma once
#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <variant>

#include "core/Result.h"

namespace scree {

enum class PropType : uint8_t {
    Bool,          // bool
    Int,           // int in [lo, hi]
    UInt,          // uint32_t
    Float,         // float in [lo, hi]
    Vec2,          // glm::vec2, each component in [lo, hi]
    Vec3,          // glm::vec3, each component in [lo, hi]
    Color,         // glm::vec3, linear RGB, each in [lo, hi]
    Direction,     // glm::vec3, never the zero vector (normalised where it is used)
    Range,         // glm::vec2 (minimum, maximum), each in [lo, hi], minimum <= maximum
    ScalarOrVec3,  // glm::vec3, written as one number when its components are equal
    Enum,          // int, written as one of the names in `enums`
    String,        // std::string
    Path,          // std::string naming a file (relative to the document); never empty when given
    OptVec3,       // std::optional<glm::vec3> (an override that may be absent)
};

// How a property's value goes from one key to the next on a timeline.
enum class Interp : uint8_t {
    None,    // not animatable
    Linear,  // numbers and vectors, component-wise
    Step,    // enums, integers, presets: holds until the next key
    Slerp,   // directions: along the great circle
    Color,   // colours: component-wise in linear RGB
};

struct EnumName {
    const char* name;
    int value;
};

namespace prop {
constexpr uint8_t kRequired = 1;         // reading fails when the key is missing
constexpr uint8_t kSkipIfDefault = 2;    // written only when it differs from the default
constexpr uint8_t kSkipIfEmpty = 4;      // strings and optionals: written only when set
constexpr uint8_t kScalarOk = 8;         // an OptVec3 read from one number means (n, n, n)
constexpr uint8_t kGpu = 16;             // deposit parameters: the shader reads it (it travels in the instance's GPU row)
constexpr uint8_t kGpuFloat = 32;        // ... as a 32-bit float (world lengths, texture coordinates); without it a half float
}  // namespace prop

struct Property {
    const char* name;  // JSON key and address segment
    PropType type;
    void* (*field)(void* object);  // the field inside its struct
    float lo = 0.f, hi = 0.f;      // allowed range (per component); unused for strings/enums
    const char* unit = "";         // "m", "deg", "1/m", "" (for the inspector and the README)
    Interp interp = Interp::None;  // None: not animatable
    std::span<const EnumName> enums = {};
    uint8_t flags = 0;
    const char* help = "";         // one line for the inspector's tooltip
    const char* label = nullptr;   // a designer's name ("Deposit line"); null: made from the name
    const char* offWord = nullptr; // a sentinel shown as a word ("off", "from density"), with its value:
    float offValue = 0.f;          // a Float at or below it, an Int equal to it

    bool animatable() const { return interp != Interp::None; }
};

// A table row with a label of its own, or with a sentinel value shown as a word.
inline Property labelled(Property p, const char* label) {
    p.label = label;
    return p;
}
inline Property withOff(Property p, float value, const char* word) {
    p.offValue = value;
    p.offWord = word;
    return p;
}
// The name a designer reads: the label, or the key made readable ("specular_deposit_strength"
// -> "Specular deposit strength").
std::string propertyLabel(const Property& p);

// The accessor of a table row: SCREE_FIELD(Sun, intensity) is a function from a Sun* (as void*) to
// its `intensity` field.
#define SCREE_FIELD(Type, member) [](void* o) -> void* { return &static_cast<Type*>(o)->member; }

// The properties of one struct, with a default-constructed instance for defaults.
struct PropertyTable {
    const char* kind;  // "deposit", "sun", "layer", ... (messages, the inspector's headings)
    std::span<const Property> properties;
    const void* defaults;

    const Property* find(std::string_view name) const;
    int indexOf(std::string_view name) const;  // -1 when absent
    size_t size() const { return properties.size(); }
};

// A property's value, typed by what it holds (an Enum is its int, a Range a vec2, a Color and a
// Direction vec3). monostate: "not set" (an override that inherits, an absent optional).
using PropValue = std::variant<std::monostate, bool, int, uint32_t, float, glm::vec2, glm::vec3, std::string>;

// The one switch over types: calls f with a reference to the field, typed as it is stored.
template <class F>
decltype(auto) visitField(const Property& p, void* object, F&& f) {
    void* at = p.field(object);
    switch (p.type) {
        case PropType::Bool: return f(*static_cast<bool*>(at));
        case PropType::Int:
        case PropType::Enum: return f(*static_cast<int*>(at));
        case PropType::UInt: return f(*static_cast<uint32_t*>(at));
        case PropType::Float: return f(*static_cast<float*>(at));
        case PropType::Vec2:
        case PropType::Range: return f(*static_cast<glm::vec2*>(at));
        case PropType::Vec3:
        case PropType::Color:
        case PropType::Direction:
        case PropType::ScalarOrVec3: return f(*static_cast<glm::vec3*>(at));
        case PropType::String:
        case PropType::Path: return f(*static_cast<std::string*>(at));
        case PropType::OptVec3: return f(*static_cast<std::optional<glm::vec3>*>(at));
    }
    return f(*static_cast<bool*>(at));  // unreachable
}
template <class F>
decltype(auto) visitField(const Property& p, const void* object, F&& f) {
    return visitField(p, const_cast<void*>(object), [&](auto& v) -> decltype(auto) { return f(std::as_const(v)); });
}

PropValue getValue(const Property& p, const void* object);
// Checks the value against the property (type, range, enum, non-zero direction, non-empty path)
// and stores it. The message is "<what is wrong>" without a path (callers add theirs).
Status setValue(const Property& p, void* object, const PropValue& value);
Status checkValue(const Property& p, const PropValue& value);
bool sameValue(const PropValue& a, const PropValue& b);  // bit-exact for floats
bool isDefault(const Property& p, const PropertyTable& t, const void* object);

// Text for messages and the inspector: 0.5, [1, 2, 3], "yaw".
std::string formatValue(const PropValue& v);
std::string typeName(PropType t);
// An enum's names as "\"yaw\" or \"random\"" (two) or "one of \"a\", \"b\", \"c\"".
std::string enumChoices(const Property& p);
const char* enumName(const Property& p, int value);  // nullptr when not a member

// Copies every property of `table` from one object to another (same struct).
void copyProperties(const PropertyTable& table, const void* from, void* to);

}  // namespace scree
