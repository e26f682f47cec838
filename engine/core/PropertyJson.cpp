#include "core/PropertyJson.h"

#include <type_traits>

namespace scree {

bool readProperty(JsonObject& obj, const Property& p, void* object) {
    const bool required = p.flags & prop::kRequired;
    if (!obj.has(p.name)) {
        if (required) {
            obj.consume(p.name);
            std::string s;
            obj.string(p.name, s, true);  // reports "required field is missing"
        }
        return false;
    }
    void* at = p.field(object);
    switch (p.type) {
        case PropType::Bool: return obj.boolean(p.name, *static_cast<bool*>(at), required);
        case PropType::Int: return obj.integer(p.name, *static_cast<int*>(at), int(p.lo), int(p.hi), required);
        case PropType::UInt: return obj.uinteger(p.name, *static_cast<uint32_t*>(at), required);
        case PropType::Float: return obj.number(p.name, *static_cast<float*>(at), p.lo, p.hi, required);
        case PropType::Vec2: return obj.vec2(p.name, *static_cast<glm::vec2*>(at), p.lo, p.hi, required);
        case PropType::Range: {
            glm::vec2 r = *static_cast<glm::vec2*>(at);
            if (!obj.vec2(p.name, r, p.lo, p.hi, required)) return false;
            if (r.x > r.y) {
                obj.errors().fail(obj.pathOf(p.name), "minimum is above maximum");
                return false;
            }
            *static_cast<glm::vec2*>(at) = r;
            return true;
        }
        case PropType::Vec3:
        case PropType::Color: return obj.vec3(p.name, *static_cast<glm::vec3*>(at), p.lo, p.hi, required);
        case PropType::Direction: {
            glm::vec3 d = *static_cast<glm::vec3*>(at);
            if (!obj.vec3(p.name, d, p.lo, p.hi, required)) return false;
            if (d.x * d.x + d.y * d.y + d.z * d.z < 1e-12f) {
                obj.errors().fail(obj.pathOf(p.name), "direction must not be the zero vector");
                return false;
            }
            *static_cast<glm::vec3*>(at) = d;
            return true;
        }
        case PropType::ScalarOrVec3: return obj.scalarOrVec3(p.name, *static_cast<glm::vec3*>(at), p.lo, p.hi, required);
        case PropType::OptVec3: {
            glm::vec3 v(0.f);
            const bool ok = (p.flags & prop::kScalarOk) ? obj.scalarOrVec3(p.name, v, p.lo, p.hi, required)
                                                        : obj.vec3(p.name, v, p.lo, p.hi, required);
            if (!ok) return false;
            *static_cast<std::optional<glm::vec3>*>(at) = v;
            return true;
        }
        case PropType::Enum: {
            std::string name;
            if (!obj.string(p.name, name, required)) return false;
            for (const EnumName& e : p.enums)
                if (name == e.name) {
                    *static_cast<int*>(at) = e.value;
                    return true;
                }
            obj.errors().fail(obj.pathOf(p.name), "expected " + enumChoices(p) + ", got \"" + name.substr(0, 64) + "\"");
            return false;
        }
        case PropType::String: return obj.string(p.name, *static_cast<std::string*>(at), required);
        case PropType::Path: {
            std::string s;
            if (!obj.string(p.name, s, required)) return false;
            if (s.empty()) {
                obj.errors().fail(obj.pathOf(p.name), "path must not be empty");
                return false;
            }
            *static_cast<std::string*>(at) = s;
            return true;
        }
    }
    return false;
}

void readProperties(JsonObject& obj, const PropertyTable& table, void* object, uint64_t* setMask, uint64_t only) {
    for (size_t i = 0; i < table.properties.size(); ++i) {
        if (!((only >> i) & 1u)) continue;
        if (readProperty(obj, table.properties[i], object) && setMask) *setMask |= 1ull << i;
    }
}

OrderedJson propertyJson(const Property& p, const void* object) {
    return visitField(p, object, [&](const auto& f) -> OrderedJson {
        using T = std::remove_cvref_t<decltype(f)>;
        if constexpr (std::is_same_v<T, glm::vec2>) {
            return OrderedJson::array({f.x, f.y});
        } else if constexpr (std::is_same_v<T, glm::vec3>) {
            if (p.type == PropType::ScalarOrVec3 && f.x == f.y && f.y == f.z) return OrderedJson(f.x);
            return OrderedJson::array({f.x, f.y, f.z});
        } else if constexpr (std::is_same_v<T, std::optional<glm::vec3>>) {
            return f ? OrderedJson::array({f->x, f->y, f->z}) : OrderedJson();
        } else if constexpr (std::is_same_v<T, int>) {
            if (p.type == PropType::Enum) {
                const char* n = enumName(p, f);
                return OrderedJson(n ? n : "");
            }
            return OrderedJson(f);
        } else {
            return OrderedJson(f);
        }
    });
}

void writeProperties(OrderedJson& j, const PropertyTable& table, const void* object, uint64_t mask) {
    for (size_t i = 0; i < table.properties.size(); ++i) {
        if (!((mask >> i) & 1u)) continue;
        const Property& p = table.properties[i];
        if ((p.flags & prop::kSkipIfDefault) && isDefault(p, table, object)) continue;
        if (p.flags & prop::kSkipIfEmpty) {
            const PropValue v = getValue(p, object);
            if (std::holds_alternative<std::monostate>(v)) continue;
            if (const std::string* s = std::get_if<std::string>(&v); s && s->empty()) continue;
        }
        j[p.name] = propertyJson(p, object);
    }
}

}  // namespace scree
