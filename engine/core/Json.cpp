#include "core/Json.h"

#include <cmath>

namespace scree {

const char* jsonTypeName(const Json& j) {
    switch (j.type()) {
        case Json::value_t::null: return "null";
        case Json::value_t::object: return "an object";
        case Json::value_t::array: return "an array";
        case Json::value_t::string: return "a string";
        case Json::value_t::boolean: return "a boolean";
        case Json::value_t::number_integer:
        case Json::value_t::number_unsigned: return "an integer";
        case Json::value_t::number_float: return "a number";
        default: return "an unsupported value";
    }
}

JsonObject::JsonObject(const Json& j, std::string path, JsonErrors& errs) : mPath(std::move(path)), mErrs(&errs) {
    if (!j.is_object()) {
        errs.fail(mPath, std::string("expected an object, got ") + jsonTypeName(j));
        return;
    }
    mObj = &j;
}

bool JsonObject::has(const char* key) const { return mObj && mObj->contains(key); }

const Json* JsonObject::field(const char* key, bool required) {
    if (!mObj) return nullptr;
    mSeen.insert(key);
    auto it = mObj->find(key);
    if (it == mObj->end()) {
        if (required) mErrs->fail(pathOf(key), "required field is missing");
        return nullptr;
    }
    return &*it;
}

namespace {
std::string rangeText(double lo, double hi) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%g, %g]", lo, hi);
    return buf;
}
}  // namespace

bool JsonObject::number(const char* key, float& out, float lo, float hi, bool required) {
    const Json* v = field(key, required);
    if (!v) return false;
    if (!v->is_number()) {
        mErrs->fail(pathOf(key), std::string("expected a number, got ") + jsonTypeName(*v));
        return false;
    }
    double d = v->get<double>();
    if (!std::isfinite(d)) {
        mErrs->fail(pathOf(key), "not a finite number (overflows a double)");
        return false;
    }
    if (d < lo || d > hi) {
        mErrs->fail(pathOf(key), "value " + v->dump() + " is outside the allowed range " + rangeText(lo, hi));
        return false;
    }
    out = static_cast<float>(d);
    return true;
}

bool JsonObject::integer(const char* key, int& out, int lo, int hi, bool required) {
    const Json* v = field(key, required);
    if (!v) return false;
    if (!v->is_number_integer()) {
        mErrs->fail(pathOf(key), std::string("expected an integer, got ") + jsonTypeName(*v));
        return false;
    }
    // Compare as signed/unsigned 64-bit to avoid overflow on huge values.
    // nlohmann stores every non-negative literal as unsigned: check both bounds in both forms.
    const bool outside = v->is_number_unsigned()
                             ? (v->get<uint64_t>() > static_cast<uint64_t>(hi) || (lo > 0 && v->get<uint64_t>() < static_cast<uint64_t>(lo)))
                             : (v->get<int64_t>() < lo || v->get<int64_t>() > hi);
    if (outside) {
        mErrs->fail(pathOf(key), "value " + v->dump() + " is outside the allowed range " + rangeText(lo, hi));
        return false;
    }
    out = static_cast<int>(v->get<int64_t>());
    return true;
}

bool JsonObject::uinteger(const char* key, uint32_t& out, bool required) {
    const Json* v = field(key, required);
    if (!v) return false;
    if (!v->is_number_integer() || (!v->is_number_unsigned() && v->get<int64_t>() < 0) ||
        v->get<uint64_t>() > 0xFFFFFFFFull) {
        mErrs->fail(pathOf(key), std::string("expected an integer in [0, 4294967295], got ") +
                                     (v->is_number_integer() ? v->dump() : jsonTypeName(*v)));
        return false;
    }
    out = static_cast<uint32_t>(v->get<uint64_t>());
    return true;
}

bool JsonObject::boolean(const char* key, bool& out, bool required) {
    const Json* v = field(key, required);
    if (!v) return false;
    if (!v->is_boolean()) {
        mErrs->fail(pathOf(key), std::string("expected true or false, got ") + jsonTypeName(*v));
        return false;
    }
    out = v->get<bool>();
    return true;
}

bool JsonObject::string(const char* key, std::string& out, bool required) {
    const Json* v = field(key, required);
    if (!v) return false;
    if (!v->is_string()) {
        mErrs->fail(pathOf(key), std::string("expected a string, got ") + jsonTypeName(*v));
        return false;
    }
    out = v->get<std::string>();
    return true;
}

bool JsonObject::numbers(const char* key, float* out, int count, float lo, float hi, bool required) {
    const Json* v = field(key, required);
    if (!v) return false;
    if (!v->is_array() || v->size() != size_t(count)) {
        mErrs->fail(pathOf(key), "expected an array of " + std::to_string(count) + " numbers, got " +
                                     (v->is_array() ? "an array of " + std::to_string(v->size()) : std::string(jsonTypeName(*v))));
        return false;
    }
    float r[4];
    for (int i = 0; i < count; ++i) {
        const Json& c = (*v)[static_cast<size_t>(i)];
        std::string p = pathOf(key) + "[" + std::to_string(i) + "]";
        if (!c.is_number()) {
            mErrs->fail(p, std::string("expected a number, got ") + jsonTypeName(c));
            return false;
        }
        double d = c.get<double>();
        if (!std::isfinite(d)) {
            mErrs->fail(p, "not a finite number (overflows a double)");
            return false;
        }
        if (d < lo || d > hi) {
            mErrs->fail(p, "value " + c.dump() + " is outside the allowed range " + rangeText(lo, hi));
            return false;
        }
        r[i] = static_cast<float>(d);
    }
    for (int i = 0; i < count; ++i) out[i] = r[i];
    return true;
}

bool JsonObject::vec3(const char* key, glm::vec3& out, float lo, float hi, bool required) {
    return numbers(key, &out.x, 3, lo, hi, required);
}

bool JsonObject::vec2(const char* key, glm::vec2& out, float lo, float hi, bool required) {
    return numbers(key, &out.x, 2, lo, hi, required);
}

bool JsonObject::scalarOrVec3(const char* key, glm::vec3& out, float lo, float hi, bool required) {
    const Json* v = field(key, required);
    if (!v) return false;
    if (v->is_number()) {
        float s = 0.f;
        if (!number(key, s, lo, hi)) return false;
        out = glm::vec3(s);
        return true;
    }
    return vec3(key, out, lo, hi, required);
}

std::optional<JsonObject> JsonObject::object(const char* key, bool required) {
    const Json* v = field(key, required);
    if (!v) return std::nullopt;
    JsonObject o(*v, pathOf(key), *mErrs);
    if (!o.valid()) return std::nullopt;
    return o;
}

const Json* JsonObject::array(const char* key, bool required) {
    const Json* v = field(key, required);
    if (!v) return nullptr;
    if (!v->is_array()) {
        mErrs->fail(pathOf(key), std::string("expected an array, got ") + jsonTypeName(*v));
        return nullptr;
    }
    return v;
}

void JsonObject::finish() {
    if (!mObj) return;
    for (auto it = mObj->begin(); it != mObj->end(); ++it) {
        if (!mSeen.count(it.key())) {
            mErrs->fail(pathOf(it.key().c_str()), "unknown field");
            return;
        }
    }
}

namespace {
// Refuses repeated keys in an object: nlohmann would silently keep the last one.
struct DuplicateKey {
    std::string key;
};

// SAX handler that only tracks the keys of each open object. Objects have few keys: a flat
// list per depth, reused across objects, keeps this linear for 10^5 instances.
struct DuplicateKeyCheck : nlohmann::json_sax<Json> {
    std::vector<std::vector<std::string>> keys;
    size_t depth = 0;
    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override {
        if (keys.size() <= depth) keys.emplace_back();
        keys[depth++].clear();
        return true;
    }
    bool key(string_t& k) override {
        std::vector<std::string>& seen = keys[depth - 1];
        if (std::find(seen.begin(), seen.end(), k) != seen.end()) throw DuplicateKey{k};
        seen.push_back(k);
        return true;
    }
    bool end_object() override {
        --depth;
        return true;
    }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    // Syntax errors are reported by the DOM parse that follows, with nlohmann's own message.
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
};


}  // namespace

Result<Json> parseJsonStrict(const std::string& text, const std::string& path) {
    Json doc;
    try {
        // First a SAX pass that refuses repeated keys (nlohmann's callback parser would do it in
        // one pass but is quadratic on large arrays of objects), then the DOM parse.
        DuplicateKeyCheck check;
        Json::sax_parse(text, &check);
        doc = Json::parse(text);
    } catch (const DuplicateKey& d) {
        JsonErrors dup{path, {}};
        dup.fail("invalid JSON", "key \"" + d.key.substr(0, 64) + "\" appears twice in one object");
        return makeError(dup.message());
    } catch (const Json::exception& e) {
        // "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> drop the tag.
        // Numbers too large for a double come as out_of_range ("number overflow parsing ...").
        std::string what = e.what();
        if (size_t p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
        return makeError(path + ": invalid JSON: " + what);
    }
    return doc;
}

Result<int> readDocumentHeader(JsonObject& root, JsonErrors& errs, const char* format, int newest, const char* kind) {
    std::string f;
    if (!root.string("format", f, true)) return makeError(errs.message());
    if (f != format) {
        errs.fail("$.format", "expected \"" + std::string(format) + "\", got \"" + f.substr(0, 64) + "\"");
        return makeError(errs.message());
    }
    int version = 0;
    if (!root.integer("version", version, 1, 1 << 30, true)) return makeError(errs.message());
    if (version > newest)
        return makeError(errs.file + ": " + kind + " version " + std::to_string(version) + " is newer than this program supports (" +
                         std::to_string(newest) + "); update Scree");
    return version;
}

}  // namespace scree
