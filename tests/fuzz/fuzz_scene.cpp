// Fuzzes the scene and preset readers. Oracle beyond "no crash": whatever parses must serialise
// and parse again to the same values, field by field (operator==), and serialise to the same text.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "deposit/Preset.h"
#include "scene/Scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    if (scree::Result<scree::DepositPreset> p = scree::parsePreset(text, "fuzz.json"); p) {
        std::string once = scree::serializePreset(*p);
        scree::Result<scree::DepositPreset> again = scree::parsePreset(once, "fuzz.json");
        if (!again || scree::serializePreset(*again) != once) std::abort();
        again->path = p->path;
        if (!(*again == *p)) std::abort();
    } else if (p.error().find('\n') != std::string::npos) {
        std::abort();
    }
    scree::Result<scree::Scene> s = scree::parseScene(text, "fuzz.json");
    if (!s) {
        if (s.error().find('\n') != std::string::npos) std::abort();  // messages are one line
        return 0;
    }
    std::string once = scree::serializeScene(*s);
    scree::Result<scree::Scene> again = scree::parseScene(once, "fuzz.json");
    if (!again) {
        std::fprintf(stderr, "re-parse failed: %s\n", again.error().c_str());
        std::abort();
    }
    if (scree::serializeScene(*again) != once) std::abort();
    again->version = s->version;  // the writer writes the newest version
    if (!(*again == *s)) {
        std::fprintf(stderr, "a value changed through the round trip\n");
        std::abort();
    }
    return 0;
}
