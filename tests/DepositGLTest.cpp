// The deposit shader's behaviour, read back from the GPU: the masks match the formulas of docs/ARCHITECTURE.md, "The deposit shader",
// pixel by pixel at any orientation, direction and profile; every deposit parameter and every
// light changes the picture; a rock at the frustum's edge is drawn, one just past it is culled.
#include <cmath>
#include <map>
#include <glm/geometric.hpp>

#include "GlTest.h"

using namespace scree;
using namespace scree::test;

namespace {
float sat(float x) { return std::clamp(x, 0.f, 1.f); }

// The lone rock of singleRock(); set() gives it another rotation and deposit (the world is reset
// to the edited scene: its assets come from the cache).
struct LoneRock {
    Uploaded u;
    explicit LoneRock(Scene s) : u(prepare(std::move(s))) {}
    void set(glm::vec3 rotation, const DepositOverride& deposit) {
        Scene s = u.scene();
        s.instances[0].rotation = rotation;
        s.instances[0].deposit = deposit;
        Status r = u.world->reset(std::move(s));
        ASSERT_TRUE(r) << r.error();
    }
    Image render(const std::string& camera, DebugView view, int size = 128) {
        RenderOptions o{.width = size, .height = size, .samples = 1, .view = view, .shelter = false};
        Result<Image> img = u.render(*u.scene().findCamera(camera), o);
        EXPECT_TRUE(img) << img.error();
        return img ? *img : Image(size, size, 4);
    }
};

glm::vec3 normalAt(const Image& normals, int x, int y) {
    const float* p = normals.at(x, y);
    return glm::normalize(glm::vec3(p[0], p[1], p[2]) * 2.f - 1.f);
}
}  // namespace

TEST_F(GL, MasksMatchTheFormulaPerPixelAtAnyOrientationDirectionAndProfile) {
    LoneRock rock(singleRock({0, 0, 0}, 0.5f, 4.f));
    const glm::vec3 rotations[] = {{0, 0, 0}, {180, 0, 0}, {37, -71, 123}, {0, 0, 90}};
    // Directions need not be unit length in the file: the shader normalises them.
    const glm::vec3 directions[] = {{0, 1, 0}, {3, 3, 0}, {-0.2f, 0.5f, -1.f}};
    const float coverage = 0.45f, transition = 4.f, shadowWidth = 0.15f;
    for (int profile : {0, 1})
        for (glm::vec3 rot : rotations)
            for (glm::vec3 dir : directions) {
                SCOPED_TRACE("profile " + std::to_string(profile) + ", rotation " + std::to_string(rot.x) + " " + std::to_string(rot.y) +
                             " " + std::to_string(rot.z) + ", direction " + std::to_string(dir.x) + " " + std::to_string(dir.y) + " " +
                             std::to_string(dir.z));
                const glm::vec3 d = glm::normalize(dir);
                // Thickness 0: cavity = mix(1, CavityMap, 0) = 1, so the mask depends on the
                // normal alone and can be computed here from the base-normal view.
                DepositOverride o;
                o.set("coverage", coverage);
                o.set("transition", transition);
                o.set("thickness", 0.f);
                o.set("shadow_width", shadowWidth);
                o.set("crevice", 0.f);
                o.set("direction", dir);
                o.set("profile", float(profile));
                rock.set(rot, o);
                int edgePixels = 0;
                for (const char* cam : {"above", "below"}) {
                    Image masks = rock.render(cam, DebugView::Masks), normals = rock.render(cam, DebugView::BaseNormal);
                    int checked = 0, zero = 0, one = 0, between = 0, worst = 0;
                    float worstErr = 0.f;
                    for (int y = 0; y < masks.height; ++y)
                        for (int x = 0; x < masks.width; ++x) {
                            if (!isGeometry(masks, x, y)) continue;
                            const glm::vec3 n = normalAt(normals, x, y);
                            const float facing = profile == 0
                                                     ? glm::dot(n, d)
                                                     : std::sqrt(glm::smoothstep(0.f, 1.f, (1.5f - glm::length(n - d)) / 1.5f));
                            const float base = facing, cov = 2.f * coverage - 1.f;
                            const float mask = sat((base + cov) * transition), shadow = sat((base + cov + shadowWidth) * transition);
                            const float* m = masks.at(x, y);
                            const float err = std::max({std::fabs(m[0] - mask), std::fabs(m[1]), std::fabs(m[2] - shadow)});
                            if (err > worstErr) worstErr = err, worst = y * masks.width + x;
                            ++checked;
                            zero += mask == 0.f;
                            one += mask == 1.f;
                            between += mask > 0.f && mask < 1.f;
                        }
                    ASSERT_GT(checked, 1500) << cam;
                    edgePixels += between;
                    EXPECT_LT(worstErr, 0.02f) << cam << ": worst pixel (" << worst % masks.width << ", " << worst / masks.width << ")";
                    (void)zero;
                    (void)one;
                }
                EXPECT_GT(edgePixels, 100) << "the edge of the deposit is in view";
            }
}

TEST_F(GL, NormalAndShadowMasksFollowTheMaskWhateverTheCavity) {
    // With thickness > 0 the cavity map enters the mask, but NormalMask = sat(Mask * Thickness)
    // and, where Mask is strictly between 0 and 1, ShadowMask = sat(Mask + ShadowWidth * Transition).
    LoneRock rock(singleRock({0, 0, 0}, 0.5f, 4.f));
    for (float thickness : {0.6f, 1.7f})
        for (glm::vec3 rot : {glm::vec3(0.f), glm::vec3(20, 150, -40)}) {
            DepositOverride o;
            o.set("coverage", 0.45f);
            o.set("transition", 3.f);
            o.set("thickness", thickness);
            o.set("shadow_width", 0.1f);
            rock.set(rot, o);
            Image masks = rock.render("above", DebugView::Masks);
            int checked = 0, edge = 0;
            for (int y = 0; y < masks.height; ++y)
                for (int x = 0; x < masks.width; ++x) {
                    if (!isGeometry(masks, x, y)) continue;
                    const float* m = masks.at(x, y);
                    ++checked;
                    ASSERT_NEAR(m[1], sat(m[0] * thickness), 0.004f) << x << "," << y;
                    if (m[0] > 0.01f && m[0] < 0.99f) {
                        ++edge;
                        ASSERT_NEAR(m[2], sat(m[0] + 0.1f * 3.f), 0.004f) << x << "," << y;
                    }
                }
            EXPECT_GT(checked, 1500);
            EXPECT_GT(edge, 100);
        }
}

namespace {
// A rock on flat ground at an angle, partly covered, with the shelter maps and sun shadows on:
// every parameter, set scene-wide (rock and ground), has something to act on.
Scene parameterStage() {
    Scene s = defaultScene();
    s.terrain.resolution = 65;
    s.terrain.size = 24.f;
    s.terrain.height = 0.f;
    s.terrain.erosion = {};
    s.layers.clear();
    Instance rock;
    rock.id = 1;
    rock.position = {0.f, 0.7f, 0.f};
    rock.rotation = {15.f, 30.f, -10.f};
    rock.scale = glm::vec3(1.2f);
    s.instances = {rock};
    s.deposit = {};
    s.deposit.preset = "snow";
    s.deposit.set("coverage", 0.55f);
    s.terrainDeposit.set("coverage", 0.12f);  // patches of bare ground
    // The sun from the camera's side: lit bare rock with highlights, drop-shadow bands in view.
    s.sun.direction = glm::normalize(glm::vec3(0.5f, 0.75f, 0.9f));
    s.cameras = {Camera{"view", {2.2f, 1.8f, 2.6f}, {0.f, 0.5f, 0.f}, 45.f}};
    return s;
}
}  // namespace

TEST_F(GL, EveryDepositParameterChangesThePicture) {
    // The alternative value of each parameter in the table; a parameter missing here fails, so a
    // new one cannot reach the GPU untested.
    struct Alt {
        float f = 0.f;
        glm::vec3 v{0.f};
        glm::vec2 v2{0.f};
    };
    std::map<std::string, Alt> alt = {
        {"coverage", {.f = 0.85f}},
        {"transition", {.f = 1.5f}},
        {"thickness", {.f = 0.05f}},
        {"shadow_width", {.f = 0.7f}},
        {"shadow_color", {.v = {0.1f, 0.1f, 0.35f}}},
        {"direction", {.v = {1.f, 0.3f, 0.f}}},
        {"profile", {.f = 1.f}},
        {"specular_strength", {.f = 30.f}},
        {"specular_deposit_strength", {.f = 4.f}},
        {"glossiness", {.f = 1.f}},
        {"glossiness_deposit", {.f = 2.f}},
        {"deposit_tiling", {.f = 0.8f}},
        {"normal_deposit_strength", {.f = 4.f}},
        {"detail_tiling", {.f = 0.6f}},
        {"rim_light", {.v = {2.f, 2.f, 2.f}}},
        {"rim_light_deposit", {.v = {2.f, 0.f, 0.f}}},
        {"rim_power", {.f = 0.5f}},
        {"deposit_color", {.v = {1.f, 0.2f, 0.2f}}},
        {"crevice", {.f = 2.f}},
        {"shelter", {.f = 0.f}},
        {"texture_offset", {.v2 = {0.37f, 0.21f}}},
        {"texture_rotation", {.f = 63.f}},
        {"line", {.f = 0.5f}},     // the ground (y 0) and the rock's lower half lose their deposit
        {"line_band", {.f = 3.f}}, // with the line at 0.2 m (below): a steeper fade-in
    };
    // A parameter that shows only with another one set: compared with the picture of that one alone.
    const std::map<std::string, std::pair<std::string, float>> companion = {{"line_band", {"line", 0.2f}}};
    for (const Property& p : depositProperties().properties) ASSERT_TRUE(alt.count(p.name)) << "no alternative value for \"" << p.name << "\"";
    struct Form {
        const char* name;
        bool merged;
        int mapping;
    };
    for (Form form : {Form{"merged, UV", true, 0}, Form{"8 textures, UV", false, 0}, Form{"merged, triplanar", true, 1}}) {
        SCOPED_TRACE(form.name);
        Uploaded u = prepare(parameterStage());
        RenderOptions o{.width = 96, .height = 96, .samples = 1, .merged = form.merged, .mapping = form.mapping};
        const Camera cam = u.scene().cameras[0];
        Image base = *u.render(cam, o);
        dumpRender(base, std::string("params_base_") + (form.merged ? "m" : "s") + std::to_string(form.mapping));
        for (const Property& p : depositProperties().properties) {
            const Alt& a = alt[p.name];
            const PropValue before = *readAddress(*parseAddress(std::string("deposit/") + p.name), u.scene(), &u.world->presets());
            PropValue v = p.type == PropType::Vec2 ? PropValue(a.v2)
                          : (p.type == PropType::Color || p.type == PropType::Direction) ? PropValue(a.v)
                          : p.type == PropType::Int ? PropValue(int(a.f)) : PropValue(a.f);
            Image ref = base;
            const auto with = companion.find(p.name);
            if (with != companion.end()) {
                u.set("deposit/" + with->second.first, with->second.second);
                ref = *u.render(cam, o);
            }
            u.set(std::string("deposit/") + p.name, v);
            Result<Image> img = u.render(cam, o);
            ASSERT_TRUE(img) << img.error();
            dumpRender(*img, std::string("params_") + p.name);
            int changed = 0;
            for (int y = 0; y < img->height; ++y)
                for (int x = 0; x < img->width; ++x)
                    for (int c = 0; c < 3; ++c)
                        if (std::fabs(img->at(x, y)[c] - ref.at(x, y)[c]) > 0.01f) {
                            ++changed;
                            break;
                        }
            EXPECT_GT(changed, 20) << p.name << " changes " << changed << " pixels (mean difference " << meanDifference(*img, ref) << ")";
            u.set(std::string("deposit/") + p.name, before);  // back as it was (unset)
            if (with != companion.end()) u.set("deposit/" + with->second.first, PropValue(std::monostate{}));
        }
        // Undone, the picture is the first one again.
        EXPECT_EQ(u.render(cam, o)->pixels, base.pixels);
    }
}

TEST_F(GL, BareParametersActOnlyOnBareSurfacesDepositParametersOnlyOnDeposit) {
    // No deposit anywhere (coverage 0, no drop shadow band): a deposit-only parameter changes no
    // pixel, a bare-surface parameter changes the picture. Then deposit everywhere the other way
    // round. Catches parameters that reach the wrong term of the shader.
    const char* bare[] = {"specular_strength", "glossiness", "rim_light"};
    const char* deposit[] = {"specular_deposit_strength", "glossiness_deposit", "rim_light_deposit", "deposit_color", "deposit_tiling",
                             "normal_deposit_strength", "texture_offset", "texture_rotation"};
    std::map<std::string, PropValue> alt = {
        {"specular_strength", 30.f}, {"glossiness", 1.f}, {"rim_light", glm::vec3(2.f)}, {"specular_deposit_strength", 30.f},
        {"glossiness_deposit", 1.f}, {"rim_light_deposit", glm::vec3(2.f, 0.f, 0.f)}, {"deposit_color", glm::vec3(1.f, 0.2f, 0.2f)},
        {"deposit_tiling", 0.8f}, {"normal_deposit_strength", 4.f}, {"texture_offset", glm::vec2(0.37f, 0.21f)}, {"texture_rotation", 63.f}};
    for (bool covered : {false, true}) {
        SCOPED_TRACE(covered ? "deposit everywhere" : "no deposit");
        Scene s = parameterStage();
        s.terrainDeposit = {};
        s.deposit.set("coverage", covered ? 1.f : 0.f);
        s.deposit.set("transition", covered ? 1000.f : 4.f);
        s.deposit.set("thickness", covered ? 1.f : 0.f);
        s.deposit.set("shadow_width", 0.f);
        s.deposit.set("crevice", 0.f);
        Uploaded u = prepare(s);
        const Camera cam = u.scene().cameras[0];
        const RenderOptions o{.width = 96, .height = 96, .samples = 1, .shelter = false};
        const Image base = *u.render(cam, o);
        auto changedPixels = [&](const char* name) {
            const PropValue before = *readAddress(*parseAddress(std::string("deposit/") + name), u.scene(), &u.world->presets());
            u.set(std::string("deposit/") + name, alt[name]);
            Image img = *u.render(cam, o);
            u.set(std::string("deposit/") + name, before);
            int n = 0;
            for (size_t i = 0; i < img.pixels.size(); i += 4)
                n += std::fabs(img.pixels[i] - base.pixels[i]) + std::fabs(img.pixels[i + 1] - base.pixels[i + 1]) +
                         std::fabs(img.pixels[i + 2] - base.pixels[i + 2]) > 1e-4f;
            return n;
        };
        for (const char* p : bare) {
            if (covered) EXPECT_LE(changedPixels(p), 3) << p << " acts where the deposit covers everything";
            else EXPECT_GT(changedPixels(p), 20) << p << " has no effect on bare rock";
        }
        for (const char* p : deposit) {
            if (covered) EXPECT_GT(changedPixels(p), 20) << p << " has no effect on the deposit";
            else EXPECT_EQ(changedPixels(p), 0) << p << " acts where there is no deposit";
        }
    }
}

namespace {
double meanLuminance(const Image& img) {
    double s = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) s += 0.2126 * img.at(x, y)[0] + 0.7152 * img.at(x, y)[1] + 0.0722 * img.at(x, y)[2];
    return s / (double(img.width) * img.height);
}
double meanChannel(const Image& img, int c) {
    double s = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) s += img.at(x, y)[c];
    return s / (double(img.width) * img.height);
}
}  // namespace

TEST_F(GL, EveryLightChangesThePictureTheWayItShould) {
    Uploaded u = prepare(parameterStage());
    const Camera cam = u.scene().cameras[0];
    RenderOptions o{.width = 96, .height = 96, .samples = 1};
    // Each light edited in the world, rendered, and undone.
    auto render = [&](const Scene& s) {
        Status r = u.world->reset(s);
        EXPECT_TRUE(r) << r.error();
        Result<Image> img = u.render(cam, o);
        EXPECT_TRUE(img) << img.error();
        return img ? *img : Image(96, 96, 4);
    };
    const Scene original = u.scene();
    const Image base = render(original);
    const double lum = meanLuminance(base);
    {
        Scene s = original;
        s.sun.intensity *= 2.f;
        EXPECT_GT(meanLuminance(render(s)), lum * 1.2) << "sun intensity";
        s.sun.intensity = 0.f;
        EXPECT_LT(meanLuminance(render(s)), lum * 0.7) << "no sun";
    }
    {
        Scene s = original;
        s.sun.color = {1.f, 0.2f, 0.2f};
        Image img = render(s);
        EXPECT_GT(meanChannel(img, 0) / meanChannel(img, 2), 1.3 * meanChannel(base, 0) / meanChannel(base, 2)) << "sun colour";
    }
    {
        Scene s = original;  // the sun from the other side: the lit faces change
        s.sun.direction = {-s.sun.direction.x, s.sun.direction.y, -s.sun.direction.z};
        EXPECT_GT(meanDifference(render(s), base), 0.01) << "sun direction";
    }
    {
        Scene s = original;
        s.sky.intensity *= 3.f;
        EXPECT_GT(meanLuminance(render(s)), lum * 1.1) << "sky intensity";
    }
    {
        Scene s = original;
        s.sky.color = {0.1f, 0.1f, 1.f};
        Image img = render(s);
        EXPECT_GT(meanChannel(img, 2) / meanChannel(img, 0), 1.05 * meanChannel(base, 2) / meanChannel(base, 0)) << "sky colour";
    }
    {
        Scene s = original;  // light from below reaches the faces that look down
        s.sky.groundColor = {2.f, 0.f, 0.f};
        EXPECT_GT(meanDifference(render(s), base), 0.002) << "ground colour";
    }
    {
        Scene s = original;
        s.sky.background = {1.f, 0.f, 0.f};
        Image img = render(s);
        EXPECT_FLOAT_EQ(img.at(48, 2)[0], 1.f) << "background";  // the top row is sky
        EXPECT_FLOAT_EQ(img.at(48, 2)[1], 0.f) << "background";
    }
}

TEST_F(GL, RockAtTheFrustumEdgeIsDrawnAndOneJustPastItIsCulled) {
    Scene s = singleRock({0, 0, 0}, 0.5f, 4.f);
    Uploaded u = prepare(s);
    const float r = u.world->rock().radius;
    // Camera at the origin looking down -Z, 40° vertical fov, square frame: the side planes are
    // at 20° from the axis. A rock 10 m away whose centre lies just outside a side plane, by less
    // than its bounding radius, pokes into the view; one a radius and a half out does not.
    Camera cam{"c", {0.f, 0.f, 0.f}, {0.f, 0.f, -1.f}, 40.f, 0.1f, 100.f};
    const float dist = 10.f, half = std::tan(glm::radians(20.f));
    // lodScale: the finest LOD whatever the distance, so culling is the only difference (cull = false
    // draws everything at LOD 0).
    RenderOptions o{.width = 64, .height = 64, .samples = 1, .view = DebugView::Masks, .shelter = false, .shadows = false, .lodScale = 1e6f};
    struct Side {
        glm::vec3 axis;  // towards the plane
        const char* name;
    };
    for (Side side : {Side{{1, 0, 0}, "right"}, Side{{-1, 0, 0}, "left"}, Side{{0, 1, 0}, "top"}, Side{{0, -1, 0}, "bottom"}}) {
        for (float outside : {0.2f, 1.5f}) {
            SCOPED_TRACE(std::string(side.name) + ", centre " + std::to_string(outside) + " radii outside");
            // Distance from the plane: the plane's normal is tilted by 20° from the side axis.
            const float cos20 = std::cos(glm::radians(20.f));
            glm::vec3 centre = glm::vec3(0.f, 0.f, -dist) + side.axis * (dist * half + outside * r / cos20);
            u.set("instances/1/position", centre);
            o.cull = true;
            Image culled = *u.render(cam, o);
            const FrameStats culledStats = u.renderer->lastStats();
            o.cull = false;
            Image all = *u.render(cam, o);
            int pixels = 0;
            for (int y = 0; y < all.height; ++y)
                for (int x = 0; x < all.width; ++x) pixels += isGeometry(all, x, y);
            if (outside < 1.f) {
                EXPECT_EQ(culledStats.instances, 1u);
                EXPECT_EQ(culledStats.culled, 0u);
                EXPECT_GT(pixels, 0) << "the rock reaches into the frame";
            } else {
                EXPECT_EQ(culledStats.instances, 0u);
                EXPECT_EQ(culledStats.culled, 1u);
                EXPECT_EQ(pixels, 0) << "a culled rock must really be out of view";
            }
            EXPECT_EQ(culled.pixels, all.pixels);
        }
    }
    // Half a radius inside the far plane the rock is drawn; a radius and a half past it, culled.
    for (float past : {-0.5f, 1.5f}) {
        u.set("instances/1/position", glm::vec3(0.f, 0.f, -(100.f + past * r)));
        o.cull = true;
        ASSERT_TRUE(u.render(cam, o));
        EXPECT_EQ(u.renderer->lastStats().instances, past < 0.f ? 1u : 0u) << "far plane, " << past;
    }
}

// The deposit line (a snow line): nothing below it, the deposit as before from a band above it.
TEST_F(GL, TheDepositLineLeavesEverythingBelowItBare) {
    Scene s = parameterStage();
    s.terrainDeposit.set("coverage", 0.9f);
    Uploaded u = prepare(s);
    const Camera cam = u.scene().cameras[0];
    const RenderOptions masks{.width = 96, .height = 96, .samples = 1, .view = DebugView::Masks};
    const RenderOptions ids{.width = 96, .height = 96, .samples = 1, .view = DebugView::InstanceId};
    const Image id = *u.render(cam, ids);
    // The mean Mask over the ground's pixels (at y 0) or the rock's (from about 0.1 m up).
    auto meanMask = [&](bool ground) {
        const Image m = *u.render(cam, masks);
        double sum = 0;
        int n = 0;
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x) {
                const int row = decodeInstanceId(id.at(x, y));
                if (row < 0 || (size_t(row) == u.world->table().terrainRow()) != ground) continue;
                sum += m.at(x, y)[0];
                ++n;
            }
        EXPECT_GT(n, 100);
        return n ? sum / n : 0.0;
    };
    const double groundBefore = meanMask(true), rockBefore = meanMask(false);
    EXPECT_GT(groundBefore, 0.5);
    EXPECT_GT(rockBefore, 0.1);
    u.set("deposit/line", 0.55f);  // the rock's middle (0.7 m) fades; its top keeps the deposit
    u.set("deposit/line_band", 0.4f);
    EXPECT_EQ(meanMask(true), 0.0) << "the ground is below the line";
    const double rockAfter = meanMask(false);
    EXPECT_GT(rockAfter, 0.02) << "the rock's top is above it";
    EXPECT_LT(rockAfter, rockBefore);
    u.set("deposit/line", -0.5f);  // below the ground by more than the band: as if there were none
    EXPECT_EQ(meanMask(true), groundBefore);
    EXPECT_EQ(meanMask(false), rockBefore);
}

TEST_F(GL, TriplanarBlendIsAsNarrowAsItsExponentMakesIt) {
    // The projections' weights, read back per pixel, against |n|^4 normalised at each pixel's
    // geometric normal (shaders/deposit.frag, TRIPLANAR_SHARPNESS): everywhere on the rock, and
    // on the faces at 45 degrees between two axes (half and half) and at 30 degrees from one
    // (0.9 of it): with k = 4 the blend spans about 30-60 degrees, where k = 1 would give
    // 0.58 at 30 degrees.
    LoneRock rock(singleRock({0, 0, 0}, 0.5f, 4.f));
    DepositOverride o;
    o.preset = "sand";  // a triplanar preset
    const float k = 4.f;
    auto expected = [&](glm::vec3 n) {
        const glm::vec3 w = glm::pow(glm::abs(n), glm::vec3(k));
        return w / (w.x + w.y + w.z);
    };
    int checked = 0, at45 = 0, at30 = 0;
    float worst = 0.f;
    for (glm::vec3 rot : {glm::vec3(0.f), glm::vec3(45.f, 20.f, 10.f), glm::vec3(0.f, 0.f, 45.f), glm::vec3(0.f, 0.f, -30.f), glm::vec3(90.f, 0.f, 30.f)}) {
        rock.set(rot, o);
        for (const char* cam : {"above", "below"}) {
            const Image weights = rock.render(cam, DebugView::TriplanarWeights, 192), normals = rock.render(cam, DebugView::GeometricNormal, 192);
            for (int y = 0; y < weights.height; ++y)
                for (int x = 0; x < weights.width; ++x) {
                    if (!isGeometry(weights, x, y)) continue;
                    const glm::vec3 n = normalAt(normals, x, y);
                    const float* p = weights.at(x, y);
                    const glm::vec3 w(p[0], p[1], p[2]), e = expected(n);
                    worst = std::max(worst, glm::length(w - e));
                    ++checked;
                    // A face at 45 degrees between X and Y (little Z): half and half.
                    const float ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
                    const float angle = glm::degrees(std::atan2(ax, ay));  // from the Y axis, in the XY plane
                    if (az < 0.1f && std::fabs(angle - 45.f) < 0.75f) {  // within 0.75 degrees: |wx - wy| <= 0.052
                        ++at45;
                        EXPECT_NEAR(w.x, w.y, 0.07f) << "a face at 45 degrees (" << x << ", " << y << ")";
                    }
                    if (az < 0.05f && std::fabs(angle - 30.f) < 1.f) {
                        ++at30;
                        EXPECT_NEAR(w.y, 0.9f, 0.04f) << "a face at 30 degrees from Y takes 0.9 of Y's projection (" << x << ", " << y << ")";
                    }
                }
        }
    }
    EXPECT_GT(checked, 3000);
    EXPECT_GT(at45, 20) << "the rock has faces at 45 degrees";
    EXPECT_GT(at30, 5) << "and at 30";
    EXPECT_LT(worst, 0.03f) << "the weights are |n|^4 normalised, per pixel";
}
