// A load and a save with no edit change no byte: every scene and preset in content/ is written
// back exactly as it is on disk (each float as the shortest text that reads back to it, keys in
// the writer's order), so a level in version control gets no diff from being opened and saved.
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>

#include "core/FileIO.h"
#include "core/Json.h"
#include "deposit/Preset.h"
#include "scene/Scene.h"

using namespace scree;
namespace fs = std::filesystem;

namespace {
std::string firstDifference(const std::string& a, const std::string& b) {
    size_t line = 1, i = 0;
    for (; i < a.size() && i < b.size() && a[i] == b[i]; ++i)
        if (a[i] == '\n') ++line;
    auto lineAt = [&](const std::string& s) {
        const size_t from = s.rfind('\n', i == 0 ? 0 : i - 1);
        const size_t start = from == std::string::npos ? 0 : from + 1;
        return s.substr(start, s.find('\n', i) - start);
    };
    return "line " + std::to_string(line) + ": file \"" + lineAt(a) + "\", written \"" + lineAt(b) + "\"";
}
// SCREE_REWRITE_CONTENT=1 writes each file back in the writer's form (after a format change; the
// goldens must still pass with the rewritten files).
void rewriteIfAsked(const fs::path& path, const std::string& out) {
    if (!std::getenv("SCREE_REWRITE_CONTENT")) return;
    Status s = writeFileAtomic(path.string(), out);
    ASSERT_TRUE(s) << s.error();
}
}  // namespace

TEST(RoundTrip, EveryContentSceneLoadsAndSavesToTheSameBytes) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(std::string(SCREE_CONTENT_DIR) + "/scenes")) {
        if (e.path().extension() != ".json") continue;
        Result<std::string> text = readTextFile(e.path().string(), 1 << 26);
        ASSERT_TRUE(text) << text.error();
        Result<Scene> s = parseScene(*text, e.path().string());
        ASSERT_TRUE(s) << s.error();
        EXPECT_EQ(s->version, kSceneVersion) << e.path() << ": an older version (a save upgrades it; write it again)";
        const std::string out = serializeScene(*s);
        rewriteIfAsked(e.path(), out);
        EXPECT_TRUE(out == *text) << e.path() << ": " << firstDifference(*text, out);
        ++n;
    }
    EXPECT_GE(n, 1);
}

TEST(RoundTrip, EveryContentPresetLoadsAndSavesToTheSameBytes) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(std::string(SCREE_CONTENT_DIR) + "/presets")) {
        if (e.path().extension() != ".json") continue;
        Result<std::string> text = readTextFile(e.path().string(), 1 << 20);
        ASSERT_TRUE(text) << text.error();
        Result<DepositPreset> p = parsePreset(*text, e.path().string());
        ASSERT_TRUE(p) << p.error();
        const std::string out = serializePreset(*p);
        rewriteIfAsked(e.path(), out);
        EXPECT_TRUE(out == *text) << e.path() << ": " << firstDifference(*text, out);
        ++n;
    }
    EXPECT_GE(n, 1);
}

TEST(RoundTrip, FloatsAreWrittenAsTheShortestTextThatReadsBackToThem) {
    // Every float of a sweep over magnitudes: written, read back as the same float, and no longer
    // than the shortest decimal of it (0.3f is "0.3", never "0.30000001192092896").
    uint32_t state = 12345;
    for (int i = 0; i < 20000; ++i) {
        state = state * 1664525u + 1013904223u;
        const float mant = float(state >> 8) / float(1 << 24);
        const float v = (mant * 2.f - 1.f) * std::pow(10.f, float(int(state % 13) - 6));
        OrderedJson j = OrderedJson::array({v});
        const std::string text = j.dump();
        const float back = Json::parse(text)[0].get<float>();
        ASSERT_EQ(back, v) << text;
        char shortest[64];
        for (int digits = 1; digits <= 9; ++digits) {
            std::snprintf(shortest, sizeof shortest, "%.*g", digits, double(v));
            if (std::strtof(shortest, nullptr) == v) break;
        }
        EXPECT_LE(text.size() - 2, std::strlen(shortest) + 4) << text << " vs " << shortest;  // + room for ".0" and "e-07" forms
    }
    EXPECT_EQ(OrderedJson(0.3f).dump(), "0.3");
    EXPECT_EQ(OrderedJson(1.f).dump(), "1.0");
}
