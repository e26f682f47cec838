// `measure orbit|fly|still|paint|play FRAMES`: wall-clock frame times of the editor doing it
// (tools/editor-measure.txt; the README's table), on stdout.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>

#include "ScriptRunner.h"

namespace scree::editor {

namespace {
struct Stats {
    double mean = 0, median = 0, p90 = 0, max = 0;
};
Stats stats(std::vector<double> v) {
    Stats s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
    s.median = v[v.size() / 2];
    s.p90 = v[std::min(v.size() - 1, v.size() * 9 / 10)];
    s.max = v.back();
    return s;
}
double msSince(std::chrono::steady_clock::time_point t0) { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(); }
}  // namespace

void ScriptRunner::measure(const ScriptCommand& c) {
    const std::string& what = arg(c, 0);
    const int n = int(num(c, 1));
    App::Injected& in = mApp.input;
    ViewportPanel& vp = mApp.viewport();
    const glm::vec2 pos = vp.position(), size = vp.size();
    mApp.realTime = true;
    std::vector<double> frames, renders;
    int shadowMaps = 0, shelterMaps = 0;
    double triangles = 0, stopToRefined = -1.0;
    auto timed = [&] {
        const auto t0 = std::chrono::steady_clock::now();
        step();
        frames.push_back(msSince(t0));
        renders.push_back(vp.renderMs());
        shadowMaps += vp.frameStats().shadowRefreshed ? 1 : 0;
        shelterMaps += vp.frameStats().shelterRefreshed;
    };
    if (what == "paint" || what == "play") {
        // paint: a brush stroke back and forth across the view's centre; play: playback.
        if (what == "paint") {
            mS.setTool(Tool::Paint);
            in.mouse = ImVec2(pos.x + size.x * 0.35f, pos.y + size.y * 0.55f);
            step();
            in.buttons[0] = true;
        } else {
            mS.setPlayhead(0.f);
            if (!mS.timeline.play.playing) mS.togglePlay();
        }
        step();
        const long renders0 = vp.renders();
        std::vector<double> changed;
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < n; ++i) {
            // Fast enough that every frame dabs (and so changes the world): the worst case.
            if (what == "paint") in.mouse.x += ((i / 30) % 2 ? -1.f : 1.f) * size.x * 0.012f;
            vp.clearDabApplied();
            const long r0 = vp.renders();
            timed();
            if (vp.dabApplied() && vp.renders() > r0) changed.push_back(frames.back());
        }
        if (what == "paint") {
            const Stats ch = stats(changed);
            std::printf("measure paint: %zu frames where a dab changed the rocks and the viewport redrew: mean %.1f ms, p90 %.1f, max %.1f (%.1f updates a second at the mean, %.1f at p90); ",
                        changed.size(), ch.mean, ch.p90, ch.max, ch.mean > 0 ? 1000.0 / ch.mean : 0.0, ch.p90 > 0 ? 1000.0 / ch.p90 : 0.0);
        }
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("measure %s: the viewport updated %ld times in %.2f s (%.1f a second); ", what.c_str(), vp.renders() - renders0, secs, double(vp.renders() - renders0) / secs);
        if (what == "paint") {
            const int dabs = vp.strokeStats().dabs;
            in.buttons[0] = false;
            step();
            std::printf("%d dabs, layer %u now %zu rocks; ", dabs, mS.currentLayer(), layerRockCount(mS.world(), mS.currentLayer()));
            mS.setTool(Tool::Select);
        } else {
            std::printf("measure play: %d frames of the scene shown in %.2f s (%.1f fps; the scene runs at %.0f fps), %d shadow and %d shelter map renders; ",
                        mS.timeline.playFrames, mS.timeline.playClock, mS.timeline.playFrames / std::max(mS.timeline.playClock, 1e-6),
                        double(mS.scene().timeline.fps), shadowMaps, shelterMaps);
            if (mS.timeline.play.playing) mS.togglePlay();
        }
    } else if (what == "orbit" || what == "fly") {
        const NavBindings& nav = mS.keymap.nav();
        const KeyChord chord = what == "fly" ? nav.look : nav.orbit;
        if (!chord.mouse()) throw Failure{1, "measure " + what + ": the navigation has no such chord"};
        in.mouse = ImVec2(pos.x + size.x * 0.5f, pos.y + size.y * 0.5f);
        step();
        in.alt = chord.mods & mods::Alt, in.shift = chord.mods & mods::Shift, in.ctrl = chord.mods & mods::Ctrl;
        in.buttons[chord.button()] = true;
        if (what == "fly" && nav.fly[0].valid()) in.keys.insert(nav.fly[0].key);
        step();
        for (int i = 0; i < n; ++i) {
            in.mouse.x += (i / 40) % 2 ? -6.f : 6.f;
            timed();
            triangles += double(vp.frameStats().triangles) / n;
        }
        in.buttons[chord.button()] = false;
        in.alt = in.shift = in.ctrl = false;
        if (nav.fly[0].valid()) in.keys.erase(nav.fly[0].key);
        // Let go: the time until the refined picture is on screen.
        const auto released = std::chrono::steady_clock::now();
        for (int i = 0; i < 400 && !vp.refined(); ++i) step();
        stopToRefined = msSince(released);
    } else {
        for (int i = 0; i < n; ++i) {
            mS.view.dirty = true;  // a still view redrawn in full (an edit, a time change)
            timed();
        }
    }
    mApp.realTime = false;
    const Stats f = stats(frames), r = stats(renders);
    const RenderTarget* t = vp.shown();
    const FrameStats& st = vp.frameStats();
    std::printf("measure %s: %d frames, viewport %dx%d (shown %dx%d, %d samples): frame mean %.1f ms, median %.1f, p90 %.1f, max %.1f; render mean %.1f ms", what.c_str(), n,
                int(size.x), int(size.y), t ? t->width() : 0, t ? t->height() : 0, t ? t->samples() : 0, f.mean, f.median, f.p90, f.max, r.mean);
    std::printf("; last frame: rocks by LOD");
    for (int l = 0; l < kMaxRockLods; ++l) std::printf("%s%zu", l ? "/" : " ", st.lodInstances[l]);
    std::printf(" + %zu impostors, %zu terrain chunks, %d draw calls", st.impostorInstances, st.terrainChunks, st.drawCalls);
    if (stopToRefined >= 0) std::printf("; refined %.0f ms after letting go; %.2f M triangles a frame, %d shadow and %d shelter map renders", stopToRefined, triangles / 1e6, shadowMaps, shelterMaps);
    std::printf("\n");
    std::fflush(stdout);
}

}  // namespace scree::editor
