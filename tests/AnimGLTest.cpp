// The timeline on rendered pixels: a coverage track that only rises never takes deposit away from
// one frame to the next, an altitude spread covers the high rocks before the low ones, and a
// played sequence uploads only the animated column.
#include <algorithm>

#include "GlTest.h"
#include "RandomEdits.h"
#include "render/Output.h"

using namespace scree;
using namespace scree::test;

namespace {
Key key(float t, float v) {
    Key k;
    k.time = t;
    k.value = v;
    return k;
}

// Each layer's coverage rises from 0 to 0.7 over [0, 4] s, spread over its rocks by altitude;
// the terrain stays bare (its coverage 0) so that the masks count rock pixels.
Scene risingScene(SpreadField field, float to = 0.7f) {
    Scene s = quickLevel(defaultScene());
    s.timeline.tracks.clear();
    for (const ScatterLayer& L : s.layers) {
        Track t;
        t.target = "layers/" + std::to_string(L.id) + "/deposit/coverage";
        t.keys = {key(0.f, 0.f), key(4.f, to)};
        t.spread.field = field;
        t.spread.duration = 3.f;
        s.timeline.tracks.push_back(t);
    }
    s.terrainDeposit.set("coverage", 0.f);
    for (ScatterLayer& L : s.layers) L.variation.coverage = 0.f;  // the jitter would blur the order
    s.timeline.duration = 8.f;
    return s;
}
const RenderOptions kMasks{.width = 128, .height = 96, .samples = 1, .view = DebugView::Masks};
const RenderOptions kIds{.width = 128, .height = 96, .samples = 1, .view = DebugView::InstanceId};
}  // namespace

TEST_F(GL, ARisingCoverageTrackNeverTakesDepositAwayFromFrameToFrame) {
    Uploaded u = prepare(risingScene(SpreadField::Altitude));
    const Camera cam = *u.scene().findCamera("close");
    Result<Image> ids = u.render(cam, kIds);
    ASSERT_TRUE(ids);
    long previous = -1;
    int rising = 0;
    for (int frame = 0; frame <= 24 * 7; frame += 12) {
        u.world->evaluate(float(frame) / 24.f);
        Result<Image> m = u.render(cam, kMasks);
        ASSERT_TRUE(m) << m.error();
        long count = 0;  // rock pixels with deposit (Mask, the red channel)
        for (int y = 0; y < m->height; ++y)
            for (int x = 0; x < m->width; ++x)
                if (decodeInstanceId(ids->at(x, y)) >= 0 && long(u.world->table().terrainRow()) != decodeInstanceId(ids->at(x, y)) &&
                    m->at(x, y)[0] > 0.5f)
                    ++count;
        EXPECT_GE(count, previous) << "frame " << frame << ": deposit pixels fell";
        rising += count > previous;
        previous = count;
    }
    EXPECT_GE(rising, 4) << "the count should grow over the frames";
    EXPECT_GT(previous, 200);
}

TEST_F(GL, AnAltitudeSpreadCoversHighRocksBeforeLowOnes) {
    Uploaded u = prepare(risingScene(SpreadField::Altitude, 1.f));
    const Camera cam = *u.scene().findCamera("");
    u.world->evaluate(3.f);  // mid-time: the first rocks are nearly done, the last have not begun
    RenderOptions idView = kIds, maskView = kMasks;
    idView.width = maskView.width = 256;
    idView.height = maskView.height = 192;
    Result<Image> ids = u.render(cam, idView);
    Result<Image> m = u.render(cam, maskView);
    ASSERT_TRUE(ids && m);
    // Per rock on screen: its height and the fraction of its pixels with deposit.
    const InstanceTable& t = u.world->table();
    std::vector<std::pair<int, int>> px(t.size(), {0, 0});
    for (int y = 0; y < m->height; ++y)
        for (int x = 0; x < m->width; ++x) {
            const int id = decodeInstanceId(ids->at(x, y));  // the row; -1: nothing
            if (id < 0 || size_t(id) >= t.size() || (t.hasTerrain && size_t(id) == t.terrainRow())) continue;
            px[size_t(id)].first++;
            px[size_t(id)].second += m->at(x, y)[0] > 0.5f;
        }
    std::vector<std::pair<float, float>> hf;  // (height, deposit fraction) of rocks with 5+ pixels
    for (size_t r = 0; r < t.size(); ++r)
        if (px[r].first >= 5) hf.push_back({t.model[r][3].y, float(px[r].second) / float(px[r].first)});
    ASSERT_GT(hf.size(), 30u);
    std::sort(hf.begin(), hf.end());
    const size_t q = hf.size() / 3;
    double low = 0, high = 0;
    for (size_t i = 0; i < q; ++i) low += hf[i].second, high += hf[hf.size() - 1 - i].second;
    EXPECT_GT(high / double(q), low / double(q) + 0.15) << "high rocks " << high / q << ", low rocks " << low / q;
}

TEST_F(GL, PlaybackUploadsOnlyTheAnimatedColumn) {
    Scene s = risingScene(SpreadField::Random);
    s.timeline.tracks.resize(1);
    Uploaded u = prepare(std::move(s));
    const Camera cam = *u.scene().findCamera("");
    ASSERT_TRUE(u.render(cam, kMasks));
    const InstanceTable& t = u.world->table();
    const size_t rows = t.layerBegin[1] - t.layerBegin[0];
    for (int frame = 1; frame < 4; ++frame) {
        u.world->evaluate(float(frame) * 0.5f);
        ASSERT_TRUE(u.renderer->sync(*u.world));
        EXPECT_EQ(u.renderer->lastSync().bytesUploaded, 16u * rows) << "frame " << frame;
        EXPECT_FALSE(u.renderer->lastSync().bufferRecreated);
        ASSERT_TRUE(u.render(cam, kMasks));
        EXPECT_FALSE(u.renderer->lastStats().shadowRefreshed) << "coverage does not move a caster";
        EXPECT_EQ(u.renderer->lastStats().shelterRefreshed, 0);
    }
}
