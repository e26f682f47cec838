// The property tables: every table reads and writes its own defaults, values are checked against
// the rows (types, ranges, enums, directions), and the one visitor reaches every field.
#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "core/Property.h"
#include "deposit/Preset.h"
#include "scatter/Scatter.h"
#include "scene/Scene.h"
#include "terrain/Erosion.h"
#include "terrain/Heightfield.h"

using namespace scree;

namespace {
std::vector<const PropertyTable*> allTables() {
    return {&depositProperties(), &variationProperties(), &terrainProperties(), &erosionProperties(), &layerProperties(),
            &overrideProperties(), &sunProperties(), &skyProperties(), &cameraProperties(), &renderProperties(),
            &instanceProperties(), &assetProperties(), &surfaceTextureProperties(), &heightmapProperties(), &presetProperties(),
            &presetTextureProperties()};
}
}  // namespace

TEST(Property, EveryTableHasUniqueNamesAndSaneRows) {
    for (const PropertyTable* t : allTables()) {
        SCOPED_TRACE(t->kind);
        ASSERT_GT(t->size(), 0u);
        std::set<std::string> names;
        for (const Property& p : t->properties) {
            EXPECT_TRUE(names.insert(p.name).second) << p.name << " twice";
            if (p.type == PropType::Enum) { EXPECT_GE(p.enums.size(), 2u) << p.name; }
            if (p.type == PropType::Float || p.type == PropType::Int) { EXPECT_LE(p.lo, p.hi) << p.name; }
            // The default of a ranged number lies in its range.
            if (p.type == PropType::Float && !(t->kind == std::string("layer") && std::string(p.name) == "count")) {
                EXPECT_TRUE(checkValue(p, getValue(p, t->defaults))) << p.name;
            }
            if (p.type == PropType::Direction) { EXPECT_EQ(p.interp, Interp::Slerp) << p.name; }
            if (p.type == PropType::Color && p.animatable()) { EXPECT_EQ(p.interp, Interp::Color) << p.name; }
        }
    }
    // The deposit table is the override mask's order: 22 parameters, all animatable.
    EXPECT_EQ(depositProperties().size(), kDepositParamCount);
    for (const Property& p : depositProperties().properties) EXPECT_TRUE(p.animatable()) << p.name;
}

TEST(Property, ValuesAreCheckedAgainstTheRow) {
    const PropertyTable& d = depositProperties();
    DepositParams p;
    EXPECT_TRUE(setValue(*d.find("coverage"), &p, 0.25f));
    EXPECT_FLOAT_EQ(p.coverage, 0.25f);
    Status s = setValue(*d.find("coverage"), &p, 2.f);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error(), "value 2 is outside the allowed range [0, 1]");
    EXPECT_FLOAT_EQ(p.coverage, 0.25f) << "a refused value changes nothing";
    EXPECT_EQ(setValue(*d.find("direction"), &p, glm::vec3(0.f)).error(), "direction must not be the zero vector");
    EXPECT_EQ(setValue(*d.find("coverage"), &p, std::string("a")).error(), "expected a number, got \"a\"");
    Sun sun;
    EXPECT_TRUE(setValue(*sunProperties().find("color"), &sun, glm::vec3(0.5f, 0.4f, 0.3f)));
    EXPECT_EQ(sun.color, glm::vec3(0.5f, 0.4f, 0.3f));
    RenderSettings r;
    const Property& tm = *renderProperties().find("tonemap");
    EXPECT_TRUE(setValue(tm, &r, int(Tonemap::None)));
    EXPECT_EQ(r.tonemap, Tonemap::None);
    EXPECT_EQ(setValue(tm, &r, 7).error(), "expected \"aces\" or \"none\", got 7");
    ScatterLayer L;
    EXPECT_EQ(setValue(*layerProperties().find("slope"), &L, glm::vec2(40.f, 10.f)).error(), "minimum is above maximum");
    InstanceOverride o;
    EXPECT_TRUE(setValue(*overrideProperties().find("position"), &o, glm::vec3(1.f)));
    EXPECT_TRUE(o.position.has_value());
    EXPECT_TRUE(setValue(*overrideProperties().find("position"), &o, std::monostate{}));
    EXPECT_FALSE(o.position.has_value());
    // Bit-exact comparison (undo restores bits): -0 is not 0.
    EXPECT_FALSE(sameValue(0.f, -0.f));
    EXPECT_TRUE(sameValue(glm::vec3(1.f), glm::vec3(1.f)));
}

TEST(Property, TheVisitorReachesEveryFieldOfTheDepositBlock) {
    // Setting every parameter through the table changes every byte the struct's fields hold: no
    // field of DepositParams is missing from its table.
    DepositParams a, b;
    std::memset(static_cast<void*>(&b), 0, sizeof b);
    for (const Property& p : depositProperties().properties)
        visitField(p, &b, [&](auto& f) {
            using T = std::remove_cvref_t<decltype(f)>;
            f = *static_cast<const T*>(p.field(&a));
        });
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "a DepositParams field that no table row reaches";
}
