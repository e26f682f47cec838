// The timeline: every interpolation mode against values computed by hand at, between and outside
// keys; automatic tangents that never overshoot; directions that stay unit length; the scene's
// timeline block read, validated and written field by field; and the world's evaluation — a pure
// function of the document and t that writes only the animated rows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "RandomEdits.h"
#include "anim/Curve.h"
#include "scene/Scene.h"
#include "world/World.h"

using namespace scree;

namespace {
const std::string kDefault = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";

const Property& coverageProp() { return *depositProperties().find("coverage"); }
const Property& directionProp() { return *depositProperties().find("direction"); }
const Property& colorProp() { return *skyProperties().find("color"); }

Key key(float t, PropValue v, KeyInterp i = KeyInterp::Bezier) {
    Key k;
    k.time = t;
    k.value = std::move(v);
    k.interp = i;
    return k;
}

Curve curve(std::vector<Key> keys, const Property& p) {
    Result<Curve> c = Curve::compile(keys, p);
    EXPECT_TRUE(c) << c.error();
    return c ? std::move(*c) : Curve();
}

std::vector<Key> threeKeys(KeyInterp i) { return {key(0.f, 0.f, i), key(2.f, 1.f, i), key(4.f, 0.5f, i)}; }
}  // namespace

// [SECTION] Curves
TEST(Curve, ConstantHoldsEachKeyUntilTheNext) {
    const Curve c = curve(threeKeys(KeyInterp::Constant), coverageProp());
    EXPECT_EQ(c.sampleScalar(-1.f), 0.f);  // before the first key: the first value
    EXPECT_EQ(c.sampleScalar(0.f), 0.f);
    EXPECT_EQ(c.sampleScalar(1.99f), 0.f);
    EXPECT_EQ(c.sampleScalar(2.f), 1.f);
    EXPECT_EQ(c.sampleScalar(3.99f), 1.f);
    EXPECT_EQ(c.sampleScalar(4.f), 0.5f);
    EXPECT_EQ(c.sampleScalar(100.f), 0.5f);  // after the last: the last value
}

TEST(Curve, LinearIsAStraightLineBetweenKeys) {
    const Curve c = curve(threeKeys(KeyInterp::Linear), coverageProp());
    EXPECT_FLOAT_EQ(c.sampleScalar(-3.f), 0.f);
    EXPECT_FLOAT_EQ(c.sampleScalar(0.5f), 0.25f);
    EXPECT_FLOAT_EQ(c.sampleScalar(1.f), 0.5f);
    EXPECT_FLOAT_EQ(c.sampleScalar(2.f), 1.f);
    EXPECT_FLOAT_EQ(c.sampleScalar(3.f), 0.75f);
    EXPECT_FLOAT_EQ(c.sampleScalar(3.5f), 0.625f);
    EXPECT_FLOAT_EQ(c.sampleScalar(9.f), 0.5f);
}

TEST(Curve, BezierWithAutomaticTangentsIsFlatAtExtremesAndEnds) {
    // The middle key is a maximum and the ends are ends: every slope is 0, so each segment is
    // p0 + (p1 - p0) (3 s^2 - 2 s^3).
    const Curve c = curve(threeKeys(KeyInterp::Bezier), coverageProp());
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(c.inSlope(i).x, 0.f);
        EXPECT_EQ(c.outSlope(i).x, 0.f);
    }
    EXPECT_FLOAT_EQ(c.sampleScalar(0.5f), 0.15625f);  // s = 1/4: 3/16 - 2/64
    EXPECT_FLOAT_EQ(c.sampleScalar(1.f), 0.5f);
    EXPECT_FLOAT_EQ(c.sampleScalar(3.f), 0.75f);       // 1 - 0.5 * 0.5
    EXPECT_FLOAT_EQ(c.sampleScalar(2.f), 1.f);
    EXPECT_FLOAT_EQ(c.sampleScalar(-1.f), 0.f);
    EXPECT_FLOAT_EQ(c.sampleScalar(5.f), 0.5f);
}

TEST(Curve, BezierHonoursTangentsGivenByHand) {
    // From (0, 0) leaving with slope 2 to (1, 1) arriving flat: at s = 1/2,
    // h00 p0 + h10 h m0 + h01 p1 + h11 h m1 = 0 + 0.125 * 2 + 0.5 + 0 = 0.75.
    std::vector<Key> keys = {key(0.f, 0.f), key(1.f, 1.f)};
    keys[0].outSlope = glm::vec3(2.f);
    keys[1].inSlope = glm::vec3(0.f);
    const Curve c = curve(keys, coverageProp());
    EXPECT_FLOAT_EQ(c.sampleScalar(0.5f), 0.75f);
    // s = 1/4: h10 = 0.140625, h01 = 0.15625: 0.140625 * 2 + 0.15625.
    EXPECT_FLOAT_EQ(c.sampleScalar(0.25f), 0.4375f);
    // A slope that overshoots is the user's choice; the world clamps to the property's range.
    keys[0].outSlope = glm::vec3(12.f);
    EXPECT_GT(curve(keys, coverageProp()).sampleScalar(0.4f), 1.f);
}

TEST(Curve, AutomaticTangentsNeverOvershootBetweenMonotoneKeys) {
    // Uneven steps and spacing: a Catmull-Rom tangent would overshoot the flat stretch.
    const std::vector<Key> keys = {key(0.f, 0.f), key(1.f, 0.9f), key(3.f, 0.92f), key(3.5f, 0.93f), key(6.f, 1.f)};
    const Curve c = curve(keys, coverageProp());
    // The middle tangents are clamped to 3x the smaller neighbouring secant.
    EXPECT_LE(c.outSlope(1).x, 3.f * 0.01f + 1e-6f);
    float prev = -1.f;
    for (int i = 0; i <= 6000; ++i) {
        const float t = float(i) * 0.001f;
        const float v = c.sampleScalar(t);
        ASSERT_GE(v, prev - 1e-6f) << "falls at t = " << t;
        size_t k = 0;
        while (k + 1 < keys.size() && keys[k + 1].time <= t) ++k;
        if (k + 1 < keys.size()) {
            ASSERT_GE(v, std::get<float>(keys[k].value) - 1e-6f) << t;
            ASSERT_LE(v, std::get<float>(keys[k + 1].value) + 1e-6f) << t;
        }
        prev = v;
    }
    // And falling keys too.
    const Curve d = curve({key(0.f, 1.f), key(1.f, 0.2f), key(4.f, 0.15f), key(5.f, 0.f)}, coverageProp());
    for (int i = 0; i <= 500; ++i) {
        const float v = d.sampleScalar(float(i) * 0.01f);
        ASSERT_LE(v, 1.f + 1e-6f);
        ASSERT_GE(v, -1e-6f);
        if (i > 100 && i < 400) { ASSERT_TRUE(v <= 0.2f + 1e-6f && v >= 0.15f - 1e-6f) << i; }
    }
}

TEST(Curve, DirectionsTravelGreatCirclesAndStayUnitLength) {
    const glm::vec3 x(1, 0, 0), y(0, 3, 0), z(0, 0, 1);  // a key need not be unit length
    for (KeyInterp mode : {KeyInterp::Linear, KeyInterp::Bezier}) {
        const Curve c = curve({key(0.f, x, mode), key(1.f, y, mode), key(2.f, z, mode)}, directionProp());
        for (int i = -10; i <= 310; ++i) {
            const glm::vec3 d = c.sampleVec(float(i) * 0.01f);
            ASSERT_NEAR(glm::length(d), 1.f, 1e-5f) << i;
        }
        // Halfway between two keys (by angle for linear) the direction bisects them.
        if (mode == KeyInterp::Linear) {
            const glm::vec3 h = c.sampleVec(0.5f);
            EXPECT_NEAR(h.x, std::sqrt(0.5f), 1e-5f);
            EXPECT_NEAR(h.y, std::sqrt(0.5f), 1e-5f);
            EXPECT_NEAR(h.z, 0.f, 1e-6f);
            const glm::vec3 q = c.sampleVec(1.25f);  // a quarter of the way from y to z: 22.5 degrees
            EXPECT_NEAR(q.y, std::cos(0.3926991f), 1e-5f);
            EXPECT_NEAR(q.z, std::sin(0.3926991f), 1e-5f);
        }
        EXPECT_NEAR(c.sampleVec(1.f).y, 1.f, 1e-6f);  // at a key: the key, normalised
        EXPECT_NEAR(c.sampleVec(-5.f).x, 1.f, 1e-6f);
        EXPECT_NEAR(c.sampleVec(5.f).z, 1.f, 1e-6f);
    }
    // Opposite keys still turn (about some axis) at unit length.
    const Curve o = curve({key(0.f, glm::vec3(0, 1, 0), KeyInterp::Linear), key(1.f, glm::vec3(0, -1, 0))}, directionProp());
    EXPECT_NEAR(glm::length(o.sampleVec(0.5f)), 1.f, 1e-5f);
    EXPECT_NEAR(o.sampleVec(0.5f).y, 0.f, 1e-5f);
}

TEST(Curve, ColoursInterpolateComponentWiseInLinearRgb) {
    const Curve c = curve({key(0.f, glm::vec3(1, 0, 0.2f), KeyInterp::Linear), key(2.f, glm::vec3(0, 1, 0.6f))}, colorProp());
    const glm::vec3 v = c.sampleVec(0.5f);
    EXPECT_FLOAT_EQ(v.x, 0.75f);
    EXPECT_FLOAT_EQ(v.y, 0.25f);
    EXPECT_FLOAT_EQ(v.z, 0.3f);
    EXPECT_TRUE(std::holds_alternative<glm::vec3>(c.sample(1.f)));
}

TEST(Curve, SteppedValuesAndBadKeysAreRefused) {
    Result<Curve> presets = Curve::compileStepped({key(0.f, std::string("snow")), key(3.f, std::string("moss"))});
    ASSERT_TRUE(presets);
    EXPECT_EQ(std::get<std::string>(presets->sample(2.9f)), "snow");
    EXPECT_EQ(std::get<std::string>(presets->sample(3.f)), "moss");
    // Integers step whatever the key says (and say so when asked for more).
    const Property& profile = *depositProperties().find("profile");
    EXPECT_FALSE(Curve::compile({key(0.f, 0), key(1.f, 1)}, profile));  // bezier on a stepped property
    Result<Curve> steps = Curve::compile({key(0.f, 0, KeyInterp::Constant), key(1.f, 1, KeyInterp::Constant)}, profile);
    ASSERT_TRUE(steps) << steps.error();
    EXPECT_EQ(std::get<int>(steps->sample(0.99f)), 0);
    auto error = [](std::vector<Key> keys, const Property& p) {
        Result<Curve> c = Curve::compile(keys, p);
        return c ? std::string() : c.error();
    };
    EXPECT_NE(error({key(1.f, 0.f), key(0.f, 1.f)}, coverageProp()).find("out of order"), std::string::npos);
    EXPECT_NE(error({key(1.f, 0.f), key(1.f, 1.f)}, coverageProp()).find("duplicate time"), std::string::npos);
    EXPECT_NE(error({key(NAN, 0.f)}, coverageProp()).find("finite"), std::string::npos);
    EXPECT_NE(error({key(0.f, 1.5f)}, coverageProp()).find("outside the allowed range"), std::string::npos);
    EXPECT_NE(error({key(0.f, NAN)}, coverageProp()).find("finite"), std::string::npos);
    EXPECT_NE(error({key(0.f, glm::vec3(0.f))}, directionProp()).find("zero vector"), std::string::npos);
    EXPECT_NE(error({}, coverageProp()).find("at least one key"), std::string::npos);
    EXPECT_NE(error({key(0.f, 1.f)}, *layerProperties().find("spacing")).find("cannot be animated"), std::string::npos);
}

// [SECTION] The scene's timeline block
namespace {
std::string withTimeline(const std::string& timeline) {
    Result<Scene> s = loadScene(kDefault);
    EXPECT_TRUE(s);
    std::string text = serializeScene(*s);
    const size_t at = text.find("\"timeline\"");
    EXPECT_NE(at, std::string::npos);
    return text.substr(0, at) + "\"timeline\": " + timeline + "\n}\n";
}
std::string parseError(const std::string& timeline) {
    Result<Scene> s = parseScene(withTimeline(timeline), "t.json");
    return s ? std::string() : s.error();
}
}  // namespace

TEST(SceneTimeline, TheDefaultSceneIsAnimatedAndItsTimelineRoundTripsFieldByField) {
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s) << s.error();
    const Timeline& t = s->timeline;
    EXPECT_GE(t.tracks.size(), 4u);
    EXPECT_EQ(t.fps, 24.f);
    // Set every setting and every kind of key to something that is not a default.
    Scene edited = *s;
    Timeline& e = edited.timeline;
    e.duration = 9.5f;
    e.fps = 30.f;
    e.loop = {1.f, 7.f};
    e.time = 2.25f;
    Track sun;
    sun.target = "sun/direction";
    sun.keys = {key(0.f, glm::vec3(0.1f, 0.9f, 0.2f), KeyInterp::Linear), key(2.f, glm::vec3(-0.5f, 0.5f, 0.f))};
    sun.keys[1].inSlope = glm::vec3(15.f, 0.f, 0.f);
    Track color;
    color.target = "sky/color";
    color.keys = {key(1.f, glm::vec3(0.2f, 0.3f, 0.4f)), key(3.f, glm::vec3(0.5f, 0.6f, 0.7f), KeyInterp::Constant)};
    color.keys[0].outSlope = glm::vec3(0.1f, 0.2f, 0.3f);
    Track preset;
    preset.target = "layers/2/deposit/preset";
    preset.keys = {key(0.f, std::string("snow"), KeyInterp::Constant), key(4.f, std::string("moss"), KeyInterp::Constant)};
    Track offset;
    offset.target = "layers/1/deposit/texture_offset";
    offset.keys = {key(0.f, glm::vec2(0.f, 1.f)), key(1.f, glm::vec2(2.f, 3.f))};
    offset.keys[1].inSlope = glm::vec3(0.5f, -0.5f, 0.f);
    offset.spread = {SpreadField::Point, 1.5f, true, glm::vec3(3.f, 0.f, -4.f), ""};
    Track fov;
    fov.target = "cameras/close/fov";
    fov.keys = {key(0.f, 40.f), key(5.f, 60.f)};
    Track own;
    own.target = "layers/1/instances/7/deposit/coverage";
    own.keys = {key(0.5f, 0.9f)};
    Track img;
    img.target = "layers/3/deposit/coverage";
    img.keys = {key(0.f, 0.1f), key(2.f, 0.4f)};
    img.spread = {SpreadField::Image, 3.f, false, glm::vec3(1, 0, 0), "../textures/boulder_mask.png"};
    e.tracks = {sun, color, preset, offset, fov, own};
    e.tracks.push_back(img);
    Result<Scene> back = parseScene(serializeScene(edited), s->path);
    ASSERT_TRUE(back) << back.error();
    ASSERT_EQ(back->timeline.tracks.size(), e.tracks.size());
    EXPECT_EQ(back->timeline.duration, e.duration);
    EXPECT_EQ(back->timeline.fps, e.fps);
    EXPECT_EQ(back->timeline.loop, e.loop);
    EXPECT_EQ(back->timeline.time, e.time);
    for (size_t i = 0; i < e.tracks.size(); ++i) {
        const Track& a = e.tracks[i];
        const Track& b = back->timeline.tracks[i];
        EXPECT_EQ(a.target, b.target);
        EXPECT_EQ(a.spread, b.spread) << a.target;
        ASSERT_EQ(a.keys.size(), b.keys.size()) << a.target;
        for (size_t k = 0; k < a.keys.size(); ++k) {
            EXPECT_EQ(a.keys[k].time, b.keys[k].time) << a.target;
            EXPECT_TRUE(sameValue(a.keys[k].value, b.keys[k].value)) << a.target << " key " << k << ": " << formatValue(b.keys[k].value);
            EXPECT_EQ(a.keys[k].interp, b.keys[k].interp) << a.target << " key " << k;
            EXPECT_EQ(a.keys[k].inSlope.has_value(), b.keys[k].inSlope.has_value()) << a.target;
            EXPECT_EQ(a.keys[k].outSlope.has_value(), b.keys[k].outSlope.has_value()) << a.target;
            if (a.keys[k].inSlope && b.keys[k].inSlope) { EXPECT_EQ(*a.keys[k].inSlope, *b.keys[k].inSlope) << a.target; }
            if (a.keys[k].outSlope && b.keys[k].outSlope) { EXPECT_EQ(*a.keys[k].outSlope, *b.keys[k].outSlope) << a.target; }
        }
    }
    EXPECT_TRUE(back->timeline == e);
    // A scene of version 4 (no timeline) still loads.
    std::string v4 = serializeScene(*s);
    v4 = v4.substr(0, v4.find(",\n  \"timeline\"")) + "\n}\n";
    v4.replace(v4.find("\"version\": " + std::to_string(kSceneVersion)), 12, "\"version\": 4");
    Result<Scene> old = parseScene(v4, "old.json");
    ASSERT_TRUE(old) << old.error();
    EXPECT_TRUE(old->timeline.empty());
}

TEST(SceneTimeline, BadTracksGetOneLineWithTheirJsonPath) {
    const std::string ok = R"({"duration": 8, "tracks": [{"target": "layers/1/deposit/coverage", "keys": [{"t": 0, "value": 0}, {"t": 2, "value": 0.5}]}]})";
    EXPECT_EQ(parseError(ok), "");
    struct Case {
        std::string timeline, expect;
    } cases[] = {
        {R"({"tracks": [{"target": "sun/intensity", "keys": [{"t": 2, "value": 1}, {"t": 1, "value": 2}]}]})",
         "t.json: $.timeline.tracks[0].keys[1].t: keys out of order: 1 comes after 2"},
        {R"({"tracks": [{"target": "sun/intensity", "keys": [{"t": 1, "value": 1}, {"t": 1, "value": 2}]}]})",
         "t.json: $.timeline.tracks[0].keys[1].t: duplicate time 1 (keys[0] has it)"},
        {R"({"tracks": [{"target": "layers/9/deposit/coverage", "keys": [{"t": 0, "value": 0}]}]})",
         "t.json: $.timeline.tracks[0].target: layers/9/deposit/coverage: no layer with id 9"},
        {R"({"tracks": [{"target": "sun/intensty", "keys": [{"t": 0, "value": 0}]}]})", "t.json: $.timeline.tracks[0].target: sun/intensty:"},
        {R"({"tracks": [{"target": "layers/1/deposit/coverage", "keys": [{"t": 0, "value": 1.5}]}]})",
         "t.json: $.timeline.tracks[0].keys[0].value: value 1.5 is outside the allowed range"},
        {R"({"tracks": [{"target": "layers/1/spacing", "keys": [{"t": 0, "value": 2}]}]})",
         "t.json: $.timeline.tracks[0].target: layers/1/spacing: \"spacing\" cannot be animated"},
        {R"({"tracks": [{"target": "sun/direction", "keys": [{"t": 0, "value": [0, 0, 0]}]}]})",
         "t.json: $.timeline.tracks[0].keys[0].value: direction must not be the zero vector"},
        {R"({"tracks": [{"target": "deposit/profile", "keys": [{"t": 0, "value": 1, "interp": "linear"}]}]})",
         "t.json: $.timeline.tracks[0].keys[0].interp: deposit/profile is stepped: only \"constant\""},
        {R"({"tracks": [{"target": "sun/intensity", "keys": [{"t": 0, "value": 1}], "spread": {"field": "random", "duration": 1}}]})",
         "t.json: $.timeline.tracks[0].spread: only a layer's deposit properties spread over its instances"},
        {R"({"tracks": [{"target": "sun/intensity", "keys": []}]})", "t.json: $.timeline.tracks[0].keys: a track needs at least one key"},
        {R"({"tracks": [{"target": "sun/intensity", "keys": [{"t": 0, "value": 1}]}, {"target": "sun/intensity", "keys": [{"t": 0, "value": 2}]}]})",
         "t.json: $.timeline.tracks[1].target: a second track for sun/intensity"},
        {R"({"tracks": [{"target": "sun/intensity", "keys": [{"t": 0, "value": 1, "interp": "cubic"}]}]})",
         "t.json: $.timeline.tracks[0].keys[0].interp: expected \"constant\", \"linear\" or \"bezier\", got \"cubic\""},
        {R"({"tracks": [{"target": "sun/intensity", "keys": [{"t": 0, "value": 1, "ease": 1}]}]})",
         "t.json: $.timeline.tracks[0].keys[0].ease: unknown field"},
        {R"({"duration": 4, "loop": [1, 6]})", "t.json: $.timeline.loop: ends after the duration"},
        {R"({"tracks": [{"target": "presets/snow/coverage", "keys": [{"t": 0, "value": 1}]}]})", "presets are not animated"},
        {R"({"tracks": [{"target": "layers/1/instances/3/position", "keys": [{"t": 0, "value": [0, 0, 0]}]}]})",
         "a scattered instance's transform is not animated"},
        {R"({"tracks": [{"target": "layers/1/deposit/coverage", "keys": [{"t": 0, "value": 0}], "spread": {"field": "image", "duration": 1}}]})",
         "t.json: $.timeline.tracks[0].spread.image: the image field needs an image"},
        {R"({"tracks": [{"target": "sun/intensity", "keys": [{"t": 0, "value": "bright"}]}]})",
         "t.json: $.timeline.tracks[0].keys[0].value: expected a number, got a string"},
    };
    for (const Case& c : cases) {
        const std::string err = parseError(c.timeline);
        EXPECT_NE(err, "") << c.timeline;
        EXPECT_EQ(err.find('\n'), std::string::npos) << err;
        EXPECT_EQ(err.rfind(c.expect, 0) == 0 || err.find(c.expect) != std::string::npos, true) << "got: " << err << "\nwanted: " << c.expect;
    }
}

// [SECTION] Evaluation
namespace {
std::unique_ptr<World> animatedWorld(const std::vector<Track>& tracks, float time = 0.f) {
    Result<Scene> s = loadScene(kDefault);
    EXPECT_TRUE(s) << s.error();
    Scene q = test::quickLevel(*s);
    q.timeline.tracks = tracks;
    q.timeline.time = time;
    Result<std::unique_ptr<World>> w = World::create(std::move(q));
    EXPECT_TRUE(w) << w.error();
    return w ? std::move(*w) : nullptr;
}

Track coverageTrack(uint32_t layer, SpreadField field, float spread) {
    Track t;
    t.target = "layers/" + std::to_string(layer) + "/deposit/coverage";
    t.keys = {key(0.f, 0.f), key(4.f, 0.8f)};
    t.spread.field = field;
    t.spread.duration = spread;
    return t;
}
}  // namespace

TEST(Evaluation, IsAPureFunctionOfTheDocumentAndTimeWhicheverWayTheTimelinePlays) {
    // The default scene's own tracks (direction, terrain, three spread layers), a single rock's
    // keys, a variation amount and the sun.
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s);
    std::vector<Track> tracks = s->timeline.tracks;
    Track own;
    own.target = "layers/1/instances/4/deposit/coverage";
    own.keys = {key(1.f, 1.f), key(3.f, 0.f)};
    Track hue;
    hue.target = "layers/2/variation/hue";
    hue.keys = {key(0.f, 0.f), key(5.f, 40.f)};
    Track sun;
    sun.target = "sun/intensity";
    sun.keys = {key(0.f, 1.f), key(5.f, 4.f)};
    tracks.insert(tracks.end(), {own, hue, sun});
    std::unique_ptr<World> w = animatedWorld(tracks);
    ASSERT_TRUE(w);
    const std::vector<float> times = {0.f, 0.7f, 2.5f, 4.1f, 7.9f, 3.3f, 1.2f, 0.f, 6.f, 2.5f};
    std::vector<InstanceTable> seen;
    for (float t : times) {
        w->evaluate(t);
        ASSERT_TRUE(w->table() == w->rebuiltTable()) << "at t = " << t;
        std::unique_ptr<World> fresh = animatedWorld(tracks, t);
        ASSERT_TRUE(fresh->table() == w->table()) << "at t = " << t << ": a world made at t differs from one played to t";
        EXPECT_EQ(fresh->evaluated().sun.intensity, w->evaluated().sun.intensity);
        seen.push_back(w->table());
    }
    EXPECT_TRUE(seen[2] == seen[9]);  // 2.5 s forwards and 2.5 s after scrubbing back
    EXPECT_FALSE(seen[1] == seen[2]);
    // The document does not change with time: saving writes the keys, not the evaluated values.
    EXPECT_EQ(w->scene().sun.intensity, s->sun.intensity);
    EXPECT_NE(w->evaluated().sun.intensity, s->sun.intensity);
    // The rock's own keys win over the layer's spread track.
    const long row = w->rowOf(*parseAddress("layers/1/instances/4"));
    if (row >= 0) {
        w->evaluate(0.5f);
        EXPECT_EQ(w->table().deposit[size_t(row)].coverage, 1.f);
        w->evaluate(5.f);
        EXPECT_EQ(w->table().deposit[size_t(row)].coverage, 0.f);
    }
}

TEST(Evaluation, WritesOnlyTheAnimatedRowsAndFields) {
    std::unique_ptr<World> w = animatedWorld({coverageTrack(2, SpreadField::Random, 2.f)});
    ASSERT_TRUE(w);
    const InstanceTable before = w->table();
    const uint64_t rev = w->revision();
    w->evaluate(2.f);
    const WorldChanges c = w->changesSince(rev);
    ASSERT_EQ(c.rows.size(), 1u);
    const size_t b = before.layerBegin[1], e = before.layerBegin[2];
    EXPECT_EQ(c.rows[0].begin, b);
    EXPECT_EQ(c.rows[0].end, e);
    EXPECT_EQ(c.rows[0].fields, 1ull << depositProperties().indexOf("coverage"));
    EXPECT_FALSE(c.sun || c.sky || c.rowsMoved || c.everything);
    ASSERT_GT(e, b + 10);
    size_t changed = 0;
    for (size_t r = 0; r < before.size(); ++r) {
        DepositParams p = before.deposit[r];
        const bool differs = std::memcmp(&p, &w->table().deposit[r], sizeof p) != 0;
        if (r < b || r >= e) { ASSERT_FALSE(differs) << "row " << r << " outside the animated layer changed"; }
        p.coverage = w->table().deposit[r].coverage;
        ASSERT_EQ(std::memcmp(&p, &w->table().deposit[r], sizeof p), 0) << "row " << r << ": more than the coverage changed";
        changed += differs;
    }
    EXPECT_GT(changed, (e - b) / 2);
    // Random offsets: instances of the layer are at different points of the track.
    float lo = 1.f, hi = 0.f;
    for (size_t r = b; r < e; ++r) lo = std::min(lo, w->table().deposit[r].coverage), hi = std::max(hi, w->table().deposit[r].coverage);
    EXPECT_GT(hi - lo, 0.2f);
    // Without tracks, evaluate changes nothing.
    std::unique_ptr<World> still = animatedWorld({});
    const uint64_t r0 = still->revision();
    still->evaluate(3.f);
    EXPECT_FALSE(still->changesSince(r0).any());
}

TEST(Evaluation, SpreadFieldsOrderTheInstances) {
    // Altitude: at mid-time the high rocks carry more deposit than the low ones.
    std::unique_ptr<World> w = animatedWorld({coverageTrack(2, SpreadField::Altitude, 3.f)});
    ASSERT_TRUE(w);
    w->evaluate(3.f);
    const InstanceTable& t = w->table();
    const size_t b = t.layerBegin[1], e = t.layerBegin[2];
    std::vector<std::pair<float, float>> hc;  // (height, coverage)
    for (size_t r = b; r < e; ++r) hc.push_back({t.model[r][3].y, t.deposit[r].coverage});
    std::sort(hc.begin(), hc.end());
    ASSERT_GT(hc.size(), 20u);
    const size_t q = hc.size() / 4;
    double low = 0, high = 0;
    for (size_t i = 0; i < q; ++i) low += hc[i].second, high += hc[hc.size() - 1 - i].second;
    EXPECT_GT(high / double(q), low / double(q) + 0.1) << "high " << high / q << " low " << low / q;
    // The coverage is monotone in height (up to the variation's jitter of this layer: +-0.1).
    for (size_t i = 1; i < hc.size(); ++i) ASSERT_GE(hc[i].second + 0.2f + 1e-5f, hc[0].second);
    // Reversed: the valley first.
    Track rev = coverageTrack(2, SpreadField::Altitude, 3.f);
    rev.spread.reverse = true;
    std::unique_ptr<World> v = animatedWorld({rev}, 3.f);
    double vlow = 0, vhigh = 0;
    std::vector<std::pair<float, float>> vc;
    for (size_t r = b; r < e; ++r) vc.push_back({v->table().model[r][3].y, v->table().deposit[r].coverage});
    std::sort(vc.begin(), vc.end());
    for (size_t i = 0; i < q; ++i) vlow += vc[i].second, vhigh += vc[vc.size() - 1 - i].second;
    EXPECT_GT(vlow, vhigh);
    // A front along +x: the -x side first.
    Track front = coverageTrack(2, SpreadField::Direction, 3.f);
    front.spread.vector = glm::vec3(1, 0, 0);
    std::unique_ptr<World> f = animatedWorld({front}, 3.f);
    double west = 0, east = 0;
    size_t nw = 0, ne = 0;
    for (size_t r = b; r < e; ++r) {
        const float x = f->table().model[r][3].x;
        if (x < -20.f) west += f->table().deposit[r].coverage, ++nw;
        if (x > 20.f) east += f->table().deposit[r].coverage, ++ne;
    }
    ASSERT_GT(nw, 5u);
    ASSERT_GT(ne, 5u);
    EXPECT_GT(west / double(nw), east / double(ne) + 0.1);
}

TEST(Evaluation, EditsKeepTheAnimatedRowsAtTheCurrentTime) {
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s);
    std::unique_ptr<World> w = animatedWorld(s->timeline.tracks, 2.f);
    ASSERT_TRUE(w);
    test::RandomEdits gen(77);
    for (int i = 0; i < 200; ++i) {
        const Edit e = gen.next(*w);
        (void)w->apply(e);
        const std::string what = std::holds_alternative<SetProperty>(e.op) ? std::get<SetProperty>(e.op).address.str() : e.label;
        const InstanceTable fresh = w->rebuiltTable();
        if (!(w->table() == fresh)) {
            for (size_t r = 0; r < fresh.size() && r < w->table().size(); ++r)
                if (std::memcmp(&fresh.deposit[r], &w->table().deposit[r], sizeof(DepositParams)) != 0 || fresh.preset[r] != w->table().preset[r] ||
                    fresh.shelterDirection[r] != w->table().shelterDirection[r]) {
                    ADD_FAILURE() << "row " << r << " of " << fresh.size() << " differs";
                    break;
                }
        }
        ASSERT_TRUE(w->table() == fresh) << "after edit " << i << " (" << what << ")";
        if (i % 20 == 19) w->evaluate(float(i) * 0.1f);
    }
}
