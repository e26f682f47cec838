// Reading JSON documents strictly: every value is type- and range-checked, every error names the
// file and a JSON path ("scene.json: $.instances[3].scale: expected a number, got a string"),
// and keys the reader did not consume are reported as unknown instead of being dropped.
//
//   JsonErrors errs{"scene.json"};
//   JsonObject root(doc, "$", errs);
//   root.number("exposure", settings.exposure, 0.f, 100.f);
//   root.finish();               // reports unknown keys
//   if (errs.failed()) return makeError(errs.message());
#pragma once
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "core/Result.h"

namespace scree {

using Json = nlohmann::json;
// What the writers build: keys in the order written, and numbers as the floats the documents
// hold, so that each is written as the shortest text that reads back to the same float ("0.3",
// not "0.30000001192092896"): a load and a save change no number nobody touched.
using OrderedJson = nlohmann::basic_json<nlohmann::ordered_map, std::vector, std::string, bool, std::int64_t, std::uint64_t, float>;

struct JsonErrors {
    std::string file;
    std::string first;  // the first error; later ones are usually consequences
    bool failed() const { return !first.empty(); }
    void fail(const std::string& path, const std::string& what) {
        if (!first.empty()) return;
        first = path + ": " + what;
        // Keys and values from the file may hold control characters (JSON escapes like "\n"):
        // the message must stay one printable line.
        for (char& c : first)
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    }
    std::string message() const { return file + ": " + first; }
};

const char* jsonTypeName(const Json& j);

// Parses a JSON document, refusing repeated keys in an object (nlohmann keeps the last one);
// errors read "<path>: invalid JSON: ...".
Result<Json> parseJsonStrict(const std::string& text, const std::string& path);

class JsonObject {
public:
    JsonObject(const Json& j, std::string path, JsonErrors& errs);

    bool valid() const { return mObj != nullptr; }
    JsonErrors& errors() { return *mErrs; }
    bool has(const char* key) const;
    const std::string& path() const { return mPath; }
    std::string pathOf(const char* key) const { return mPath + "." + key; }

    // Each reader leaves `out` untouched when the key is absent (and not required) or invalid.
    bool number(const char* key, float& out, float lo, float hi, bool required = false);
    bool integer(const char* key, int& out, int lo, int hi, bool required = false);
    bool uinteger(const char* key, uint32_t& out, bool required = false);
    bool boolean(const char* key, bool& out, bool required = false);
    bool string(const char* key, std::string& out, bool required = false);
    // A 3-vector; each component in [lo, hi].
    bool vec3(const char* key, glm::vec3& out, float lo, float hi, bool required = false);
    bool vec2(const char* key, glm::vec2& out, float lo, float hi, bool required = false);
    // A scalar s (meaning s,s,s) or a 3-vector.
    bool scalarOrVec3(const char* key, glm::vec3& out, float lo, float hi, bool required = false);

    // Sub-object and array accessors; null when absent (an error when required or mistyped).
    std::optional<JsonObject> object(const char* key, bool required = false);
    const Json* array(const char* key, bool required = false);
    // Marks a key consumed without reading it (e.g. "format"/"version" handled elsewhere).
    void consume(const char* key) { mSeen.insert(key); }

    // Reports the first key that no reader consumed.
    void finish();

private:
    const Json* field(const char* key, bool required);
    bool numbers(const char* key, float* out, int count, float lo, float hi, bool required);

    const Json* mObj = nullptr;
    std::string mPath;
    JsonErrors* mErrs;
    std::set<std::string> mSeen;
};

// The header every Scree document starts with: "format" must be `format`, "version" an integer
// from 1 to `newest` (a newer one is refused: "update Scree"). Returns the version.
Result<int> readDocumentHeader(JsonObject& root, JsonErrors& errs, const char* format, int newest, const char* kind);

}  // namespace scree
