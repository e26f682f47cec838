// The live renderer: only what an edit changed goes to the GPU, the depth maps are kept while
// their casters and directions stay, a long edit session undone renders the original picture to
// the byte, render targets and picking.
#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <fstream>
#include <set>

#include "GlTest.h"
#include "RandomEdits.h"

using namespace scree;
using namespace scree::test;

namespace {
Uploaded quickDefault() { return prepare(quickLevel(defaultScene())); }
const RenderOptions kSmall{.width = 96, .height = 64, .samples = 1};
// The camera turned `deg` degrees about the vertical through its target.
Camera orbited(const Camera& start, float deg) {
    Camera c = start;
    c.position = c.target + glm::vec3(glm::rotate(glm::mat4(1.f), glm::radians(deg), glm::vec3(0, 1, 0)) * glm::vec4(c.position - c.target, 0.f));
    return c;
}
}  // namespace

TEST_F(GL, AnEditUploadsOnlyTheColumnsAndRowsItChanged) {
    Uploaded u = quickDefault();
    const Camera cam = *u.scene().findCamera("");
    ASSERT_TRUE(u.render(cam, kSmall));
    const InstanceTable& t = u.world->table();
    const size_t b = t.layerBegin[1], e = t.layerBegin[2];
    const std::string rock = u.world->addressOf(b + 1).str();
    u.set(rock + "/deposit/coverage", 0.2f);  // the override record appears
    ASSERT_TRUE(u.render(cam, kSmall));
    // One instance's coverage: one row's coverage column (one vec4).
    u.set(rock + "/deposit/coverage", 0.8f);
    ASSERT_TRUE(u.renderer->sync(*u.world));
    EXPECT_EQ(u.renderer->lastSync().rowsPacked, 1u);
    EXPECT_EQ(u.renderer->lastSync().bytesUploaded, 16u);
    EXPECT_FALSE(u.renderer->lastSync().bufferRecreated);
    // A layer's coverage: its rows, one column.
    u.set("layers/" + std::to_string(u.scene().layers[1].id) + "/deposit/coverage", 0.35f);
    ASSERT_TRUE(u.renderer->sync(*u.world));
    EXPECT_EQ(u.renderer->lastSync().bytesUploaded, 16u * (e - b));
    // The sun: nothing.
    u.set("sun/intensity", 2.f);
    ASSERT_TRUE(u.renderer->sync(*u.world));
    EXPECT_EQ(u.renderer->lastSync().bytesUploaded, 0u);
    // A moved rock: its matrices (model and normal, 7 vec4).
    u.set(rock + "/rotation", glm::vec3(10.f, 20.f, 30.f));
    ASSERT_TRUE(u.renderer->sync(*u.world));
    EXPECT_GE(u.renderer->lastSync().bytesUploaded, 16u * 7u);
}

// On a level wider than the depth maps reach (the bundled large level: 512 m), the maps are fitted
// around the orbit pivot; the radius from the view's corners moved in its last bits as the camera
// turned, and every orbit frame re-rendered both maps (1.1 s a frame in the editor on 10^5 rocks).
TEST_F(GL, DepthMapsSurviveAnOrbitOnALevelWiderThanTheirReach) {
    Scene s = quickLevel(defaultScene());
    s.terrain.size = 512.f;
    for (Camera& c : s.cameras) {
        c.position *= 4.f;
        c.target *= 4.f;
        c.farPlane = 2048.f;
    }
    Uploaded u = prepare(s);
    const Camera start = *u.scene().findCamera("");
    auto orbit = [&](float deg) { return orbited(start, deg); };
    ASSERT_TRUE(u.render(orbit(0.f), kSmall));
    EXPECT_TRUE(u.renderer->lastStats().shadowRefreshed);
    for (float deg : {3.3f, 7.9f, 13.1f, 41.7f, 101.3f, 187.9f, 263.3f}) {
        ASSERT_TRUE(u.render(orbit(deg), kSmall));
        EXPECT_FALSE(u.renderer->lastStats().shadowRefreshed) << deg;
        EXPECT_EQ(u.renderer->lastStats().shelterRefreshed, 0) << deg;
    }
}

TEST_F(GL, DepthMapsAreKeptUntilTheirCastersOrDirectionsChange) {
    Uploaded u = quickDefault();
    const Camera start = *u.scene().findCamera("");
    auto orbit = [&](float deg) { return orbited(start, deg); };
    ASSERT_TRUE(u.render(orbit(0.f), kSmall));
    EXPECT_TRUE(u.renderer->lastStats().shadowRefreshed);
    EXPECT_GT(u.renderer->lastStats().shelterRefreshed, 0);
    // Orbiting the camera keeps both.
    for (float deg : {10.f, 45.f, 170.f}) {
        ASSERT_TRUE(u.render(orbit(deg), kSmall));
        EXPECT_FALSE(u.renderer->lastStats().shadowRefreshed) << deg;
        EXPECT_EQ(u.renderer->lastStats().shelterRefreshed, 0) << deg;
    }
    // Coverage, colour and preset edits keep them too.
    const std::string layer = "layers/" + std::to_string(u.scene().layers[0].id);
    u.set(layer + "/deposit/coverage", 0.7f);
    u.set("deposit/deposit_color", glm::vec3(0.9f, 0.8f, 0.8f));
    u.set(layer + "/deposit/preset", std::string("sand"));
    ASSERT_TRUE(u.render(orbit(0.f), kSmall));
    EXPECT_FALSE(u.renderer->lastStats().shadowRefreshed);
    EXPECT_EQ(u.renderer->lastStats().shelterRefreshed, 0);
    // The sun's direction: the shadow map, not the shelter maps.
    u.set("sun/direction", glm::vec3(-0.4f, 0.8f, 0.3f));
    ASSERT_TRUE(u.render(orbit(0.f), kSmall));
    EXPECT_TRUE(u.renderer->lastStats().shadowRefreshed);
    EXPECT_EQ(u.renderer->lastStats().shelterRefreshed, 0);
    // A deposit direction: that shelter map.
    u.set(layer + "/deposit/direction", glm::vec3(0.5f, 1.f, 0.f));
    ASSERT_TRUE(u.render(orbit(0.f), kSmall));
    EXPECT_FALSE(u.renderer->lastStats().shadowRefreshed);
    EXPECT_GT(u.renderer->lastStats().shelterRefreshed, 0);
    // A caster moved: both.
    u.set(u.world->addressOf(u.world->table().layerBegin[0]).str() + "/position", glm::vec3(3.f, 4.f, 5.f));
    ASSERT_TRUE(u.render(orbit(0.f), kSmall));
    EXPECT_TRUE(u.renderer->lastStats().shadowRefreshed);
    EXPECT_GT(u.renderer->lastStats().shelterRefreshed, 0);
}

TEST_F(GL, RenderAfterTwoThousandEditsUndoneIsByteIdenticalToTheOriginal) {
    Uploaded u = quickDefault();
    const Camera cam = *u.scene().findCamera("");
    const RenderOptions o{.width = 128, .height = 96, .samples = 2};
    const Image original = *u.render(cam, o);
    RandomEdits gen(11);
    std::vector<Edit> inverses;
    for (int i = 0; i < 2000; ++i) {
        Result<Edit> inv = u.world->apply(gen.next(*u.world));
        if (inv) inverses.push_back(*inv);
        if (i % 100 == 0) {
            ASSERT_TRUE(u.render(cam, kSmall));  // the GPU copy follows along the way
        }
    }
    ASSERT_GT(inverses.size(), 1800u);
    for (auto it = inverses.rbegin(); it != inverses.rend(); ++it) ASSERT_TRUE(u.world->apply(*it));
    const Image after = *u.render(cam, o);
    EXPECT_EQ(after.pixels, original.pixels);
    // And a fresh renderer draws the same.
    auto fresh = Renderer::create();
    ASSERT_TRUE(fresh);
    EXPECT_EQ((*fresh)->renderImage(*u.world, cam, o)->pixels, original.pixels);
}

TEST_F(GL, RenderTargetsOfAnySizeAndThePresentedPicture) {
    Uploaded u = quickDefault();
    const Camera cam = *u.scene().findCamera("");
    auto a = RenderTarget::create(80, 60, 1), b = RenderTarget::create(40, 30, 4);
    ASSERT_TRUE(a && b);
    ASSERT_TRUE(u.renderer->render(*u.world, cam, {}, **a));
    ASSERT_TRUE(u.renderer->render(*u.world, cam, {}, **b));
    Image ia = *u.renderer->readPixels(**a), ib = *u.renderer->readPixels(**b);
    EXPECT_EQ(ia.width, 80);
    EXPECT_EQ(ib.width, 40);
    // The same picture as renderImage at that size.
    EXPECT_EQ(ia.pixels, u.render(cam, {.width = 80, .height = 60, .samples = 1})->pixels);
    // Presented (the viewport's texture): the tone-mapped sRGB picture, as saveRender writes it.
    ASSERT_TRUE(u.renderer->present(**a, u.scene().render.exposure, u.scene().render.tonemap));
    ASSERT_NE((*a)->displayTexture(), 0u);
    Image shown = *u.renderer->readDisplayPixels(**a);
    double worst = 0;
    for (int y = 0; y < 60; ++y)
        for (int x = 0; x < 80; ++x)
            for (int c = 0; c < 3; ++c) {
                const float want = linearToSrgb(tonemap(u.scene().render.tonemap, ia.at(x, y)[c] * u.scene().render.exposure));
                worst = std::max(worst, double(std::fabs(shown.at(x, y)[c] - want)));
            }
    EXPECT_LT(worst, 2.5 / 255.0);
}

TEST_F(GL, PickingFindsTheInstanceAndTheSurfaceUnderTheCursor) {
    Uploaded u = quickDefault();
    const Camera cam = *u.scene().findCamera("close");
    const int W = 160, H = 120;
    Image ids = *u.render(cam, {.width = W, .height = H, .samples = 1, .view = DebugView::InstanceId});
    const long terrain = long(u.world->table().terrainRow());
    // A pixel of some rock, and one of the terrain.
    int rx = -1, ry = -1, tx = -1, ty = -1;
    for (int y = 0; y < H && rx < 0; ++y)
        for (int x = 0; x < W; ++x) {
            const int id = decodeInstanceId(ids.at(x, y));
            if (id >= 0 && id != terrain && x > 2 && y > 2) rx = x, ry = y;
            if (id == terrain && tx < 0) tx = x, ty = y;
            if (rx >= 0) break;
        }
    ASSERT_GE(rx, 0);
    ASSERT_GE(tx, 0);
    Result<PickHit> hit = u.renderer->pick(*u.world, cam, W, H, rx, ry);
    ASSERT_TRUE(hit) << hit.error();
    ASSERT_TRUE(hit->hit);
    EXPECT_EQ(hit->row, long(decodeInstanceId(ids.at(rx, ry))));
    EXPECT_EQ(hit->address, u.world->addressOf(size_t(hit->row)));
    EXPECT_EQ(hit->address.kind, ObjectKind::LayerInstance);
    // The position is on that rock: inside its bounding sphere.
    const glm::mat4& m = u.world->table().model[size_t(hit->row)];
    const float s = std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
    EXPECT_LE(glm::distance(hit->position, glm::vec3(m[3])), u.world->rock().radius * s * 1.01f);
    // The terrain: its address, and a point on the ground.
    Result<PickHit> ground = u.renderer->pick(*u.world, cam, W, H, tx, ty);
    ASSERT_TRUE(ground && ground->hit);
    EXPECT_EQ(ground->address.str(), "terrain");
    EXPECT_NEAR(ground->position.y, u.world->terrain()->height(ground->position.x, ground->position.z), 0.15f);
    // A rectangle: exactly the rocks the id view shows there.
    const int x0 = 20, y0 = 30, x1 = 120, y1 = 100;
    std::set<std::string> want;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const int id = decodeInstanceId(ids.at(x, y));
            if (id >= 0 && id != terrain) want.insert(u.world->addressOf(size_t(id)).str());
        }
    Result<std::vector<Address>> rect = u.renderer->pickRect(*u.world, cam, W, H, x0, y0, x1, y1);
    ASSERT_TRUE(rect) << rect.error();
    std::set<std::string> got;
    for (const Address& a : *rect) got.insert(a.str());
    EXPECT_GT(want.size(), 3u);
    EXPECT_EQ(got, want);
    // The sky: nothing.
    Camera up = cam;
    up.target = cam.position + glm::vec3(0.f, 1.f, 0.1f);
    Result<PickHit> sky = u.renderer->pick(*u.world, up, W, H, W / 2, H / 2);
    ASSERT_TRUE(sky);
    EXPECT_FALSE(sky->hit);
}

TEST_F(GL, EachAssetIsDrawnWithItsOwnMeshInOneInstancedDrawPerLod) {
    // Two rocks side by side, the left one the bundled rock, the right one a wide flat plate:
    // the right one's silhouette is the plate's (wider than tall), and the frame has one draw per
    // asset and LOD.
    Scene scene = singleRock(glm::vec3(0.f), 0.f, 0.1f);
    AssetDesc plate = scene.assets.front();
    plate.name = "plate";
    plate.mesh = testing::TempDir() + "/plate_gl.obj";
    {
        std::ofstream f(plate.mesh);
        f << "v -1.5 -0.15 1\nv 1.5 -0.15 1\nv 1.5 0.15 1\nv -1.5 0.15 1\nv -1.5 -0.15 -1\nv 1.5 -0.15 -1\nv 1.5 0.15 -1\nv -1.5 0.15 -1\n"
             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
             "f 1/1 2/2 3/3 4/4\nf 6/1 5/2 8/3 7/4\nf 5/1 1/2 4/3 8/4\nf 2/1 6/2 7/3 3/4\nf 4/1 3/2 7/3 8/4\nf 5/1 6/2 2/3 1/4\n";
    }
    plate.subdivision = 1;
    scene.assets.push_back(plate);
    scene.instances[0].position = {-1.8f, 0.f, 0.f};
    Instance right = scene.instances[0];
    right.id = 2;
    right.position = {1.8f, 0.f, 0.f};
    right.asset = "plate";
    scene.instances.push_back(right);
    scene.cameras = {Camera{"front", {0.f, 0.f, 9.f}, {0.f, 0.f, 0.f}, 45.f}};
    Uploaded u = prepare(scene);
    ASSERT_TRUE(u.world);
    const RenderOptions o{.width = 160, .height = 96, .samples = 1, .view = DebugView::InstanceId, .dropShadow = false, .shelter = false, .shadows = false, .cull = false};
    Result<Image> img = u.render(u.scene().cameras[0], o);
    ASSERT_TRUE(img) << img.error();
    dumpRender(*img, "two_assets");
    // Extent of each instance's pixels.
    auto extent = [&](long row) {
        int x0 = 1 << 20, x1 = -1, y0 = 1 << 20, y1 = -1;
        for (int y = 0; y < img->height; ++y)
            for (int x = 0; x < img->width; ++x)
                if (decodeInstanceId(img->at(x, y)) == row) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        return glm::ivec4(x0, y0, x1, y1);
    };
    const glm::ivec4 rock = extent(0), slab = extent(1);
    ASSERT_GE(rock.z, rock.x) << "the rock is drawn";
    ASSERT_GE(slab.z, slab.x) << "the plate is drawn";
    const float slabAspect = float(slab.z - slab.x + 1) / float(slab.w - slab.y + 1);
    const float rockAspect = float(rock.z - rock.x + 1) / float(rock.w - rock.y + 1);
    EXPECT_GT(slabAspect, 4.f) << "3 m wide, 0.3 m tall";
    EXPECT_LT(rockAspect, 2.5f);
    EXPECT_GT(rock.x, 0);
    EXPECT_LT(rock.z, slab.x) << "the rock on the left, the plate on the right";
    // Without culling every rock is at LOD 0: one draw per asset.
    EXPECT_EQ(u.renderer->lastStats().lodInstances[0], 2u);
    EXPECT_EQ(u.renderer->lastStats().drawCalls, 2);
    // Both on the plate: one draw.
    u.set("instances/1/asset", std::string("plate"));
    ASSERT_TRUE(u.render(u.scene().cameras[0], o));
    EXPECT_EQ(u.renderer->lastStats().drawCalls, 1);
}
