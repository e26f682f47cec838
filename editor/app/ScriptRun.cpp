// Runs a --script (editor/core/Script.h): each command acts through the same code paths as the
// UI (input is injected into ImGui's IO, frame by frame, with a fixed time step), and the expect-*
// commands check the outcome. The first failed expectation ends the run with status 1.
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>
#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID
#include <numeric>
#include <thread>

#include "../core/Inspect.h"
#include "App.h"
#include "Keys.h"

namespace scree::editor {

namespace fs = std::filesystem;

namespace {
struct Failure {
    int status;
    std::string message;
};
float num(const ScriptCommand& c, size_t i) {
    if (i >= c.args.size()) throw Failure{2, "argument " + std::to_string(i + 1) + " is missing"};
    try {
        size_t used = 0;
        float v = std::stof(c.args[i], &used);
        if (used != c.args[i].size()) throw std::invalid_argument("");
        return v;
    } catch (const std::exception&) {
        throw Failure{2, "\"" + c.args[i] + "\" is not a number"};
    }
}
const std::string& arg(const ScriptCommand& c, size_t i) {
    if (i >= c.args.size()) throw Failure{2, "argument " + std::to_string(i + 1) + " is missing"};
    return c.args[i];
}
void check(bool ok, const std::string& what) {
    if (!ok) throw Failure{1, what};
}
void must(const Status& s) {
    if (!s) throw Failure{1, s.error()};
}
Address address(const World& w, const std::string& text) {
    Result<Address> a = w.resolve(text);
    if (!a) throw Failure{2, a.error()};
    return *a;
}
// A value for a property from script words, by the property's type.
PropValue parseValue(const Property* p, const ScriptCommand& c, size_t from) {
    if (!p) return arg(c, from);  // a preset name
    if (arg(c, from) == "unset") return std::monostate{};
    switch (p->type) {
        case PropType::Bool: return arg(c, from) == "true" || arg(c, from) == "1";
        case PropType::Int: return int(std::lround(num(c, from)));
        case PropType::UInt: return uint32_t(std::lround(num(c, from)));
        case PropType::Float: return num(c, from);
        case PropType::Vec2:
        case PropType::Range: return glm::vec2(num(c, from), num(c, from + 1));
        case PropType::Enum:
            for (const EnumName& e : p->enums)
                if (arg(c, from) == e.name) return e.value;
            throw Failure{2, "\"" + arg(c, from) + "\" is not " + enumChoices(*p)};
        case PropType::String:
        case PropType::Path: return arg(c, from);
        default: {
            if (c.args.size() == from + 1) return glm::vec3(num(c, from));
            return glm::vec3(num(c, from), num(c, from + 1), num(c, from + 2));
        }
    }
}
bool close(const PropValue& a, const PropValue& b, float tol) {
    if (a.index() != b.index()) return false;
    if (const float* x = std::get_if<float>(&a)) return std::fabs(*x - std::get<float>(b)) <= tol;
    if (const glm::vec3* x = std::get_if<glm::vec3>(&a)) return glm::all(glm::lessThanEqual(glm::abs(*x - std::get<glm::vec3>(b)), glm::vec3(tol)));
    if (const glm::vec2* x = std::get_if<glm::vec2>(&a)) return glm::all(glm::lessThanEqual(glm::abs(*x - std::get<glm::vec2>(b)), glm::vec2(tol)));
    return sameValue(a, b);
}
int button(const std::string& b) {
    if (b == "left") return 0;
    if (b == "right") return 1;
    if (b == "middle") return 2;
    throw Failure{2, "\"" + b + "\" is not left, right or middle"};
}
Handle handleNamed(const std::string& n) {
    static const std::pair<const char*, Handle> names[] = {{"x", Handle::X},   {"y", Handle::Y},   {"z", Handle::Z},   {"xy", Handle::XY}, {"xz", Handle::XZ},
                                                           {"yz", Handle::YZ}, {"ground", Handle::Ground}, {"rx", Handle::RX}, {"ry", Handle::RY}, {"rz", Handle::RZ},
                                                           {"sx", Handle::SX}, {"sy", Handle::SY}, {"sz", Handle::SZ}, {"s", Handle::SUniform}};
    for (const auto& [k, h] : names)
        if (n == k) return h;
    throw Failure{2, "\"" + n + "\" is not a gizmo handle (x y z xy xz yz ground rx ry rz sx sy sz s)"};
}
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
}  // namespace

void App::step(int frames) {
    for (int i = 0; i < frames && !mQuit; ++i) frame();
}

Status App::execute(const ScriptCommand& c) {
    World& w = mDoc->world();
    const std::string& v = c.verb;
    auto mods = [&](size_t from) {
        mIn.ctrl = mIn.shift = mIn.alt = false;
        for (size_t i = from; i < c.args.size(); ++i) {
            if (c.args[i] == "ctrl") mIn.ctrl = true;
            else if (c.args[i] == "shift") mIn.shift = true;
            else if (c.args[i] == "alt") mIn.alt = true;
        }
    };
    auto clickAt = [&](ImVec2 p, int b, size_t modsFrom) {
        mods(modsFrom);
        mIn.mouse = p;
        step();
        mIn.buttons[b] = true;
        step();
        mIn.buttons[b] = false;
        step();
        mIn.ctrl = mIn.shift = mIn.alt = false;
        step();
    };
    auto dragFromTo = [&](ImVec2 a, ImVec2 b, int btn, int steps) {
        mIn.mouse = a;
        step();
        mIn.buttons[btn] = true;
        step();
        for (int k = 1; k <= steps; ++k) {
            const float t = float(k) / float(steps);
            mIn.mouse = ImVec2(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t);
            step();
        }
        mIn.buttons[btn] = false;
        step();
        mIn.ctrl = mIn.shift = mIn.alt = false;
        step();
    };
    if (v == "wait") step(int(num(c, 0)));
    else if (v == "settle") {
        for (int i = 0; i < 2000 && (mDoc->busy() || !mRefined || mDirtyView); ++i) {
            if (mDoc->busy()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
            step();
        }
        step(2);
    } else if (v == "print") {
        std::string t;
        for (const std::string& a : c.args) t += (t.empty() ? "" : " ") + a;
        std::printf("%s\n", t.c_str());
        std::fflush(stdout);
    } else if (v == "open") {
        if (Status s = openDocument(arg(c, 0), true, false); !s) throw Failure{2, s.error()};  // bad input
        step();
    } else if (v == "new") {
        newDocument();
        step();
    } else if (v == "save") {
        if (c.args.empty()) check(saveDocument(), "save failed");
        else saveDocumentAs(arg(c, 0)), check(!mDoc->dirty() && mDoc->path() == arg(c, 0), "save as " + arg(c, 0) + " failed");
        step();
    } else if (v == "quit") {
        requestClose(1);
        step(2);
    } else if (v == "answer") {
        const std::string& a = arg(c, 0);
        unsavedAnswer(a == "save" ? 0 : a == "discard" ? 1 : 2);
        step(2);
    } else if (v == "recover") {
        check(mRecoveryOffered, "no recovery was offered");
        recoverNow();
        step(2);
    } else if (v == "discard-recovery") {
        discardRecovery();
        step(2);
    } else if (v == "expect-recovery") {
        check(mRecoveryOffered == (arg(c, 0) == "yes"), std::string("a recovery was ") + (mRecoveryOffered ? "" : "not ") + "offered");
    } else if (v == "autosave") {
        must(mDoc->autosave());
    } else if (v == "prefs") {
        const std::string& k = arg(c, 0);
        if (k == "navigation") mPrefs.navigation = arg(c, 1) == "blender" ? Navigation::Blender : Navigation::Unreal;
        else if (k == "autosave") mPrefs.autosaveSeconds = num(c, 1), mAutosaveClock = 0.0;
        else if (k == "samples") mPrefs.viewportSamples = int(num(c, 1));
        else if (k == "interactive") mPrefs.interactiveScale = num(c, 1);
        else throw Failure{2, "unknown preference \"" + k + "\""};
        mDirtyView = true;
    } else if (v == "mouse" || v == "vmouse") {
        const ImVec2 o = v == "vmouse" ? mViewPos : ImVec2(0, 0);
        mIn.mouse = ImVec2(o.x + num(c, 0), o.y + num(c, 1));
        step();
    } else if (v == "press" || v == "release") {
        mIn.buttons[button(arg(c, 0))] = v == "press";
        step();
    } else if (v == "click" || v == "vclick") {
        const ImVec2 o = v == "vclick" ? mViewPos : ImVec2(0, 0);
        clickAt(ImVec2(o.x + num(c, 0), o.y + num(c, 1)), 0, 2);
    } else if (v == "vclick-layer-rock") {  // vclick-layer-rock LAYER N [mods]: clicks the N-th of the layer's rocks whose centre is in view
        const int li = w.scene().layerIndex(uint32_t(num(c, 0)));
        check(li >= 0, "no layer " + arg(c, 0));
        int k = int(num(c, 1));
        bool clicked = false;
        for (size_t r = w.table().layerBegin[size_t(li)]; r < w.table().layerBegin[size_t(li) + 1] && !clicked; ++r) {
            bool front = false;
            const glm::vec2 p = project(glm::vec3(w.table().model[r][3]), &front);
            if (!front || p.x < 20 || p.y < 40 || p.x > mViewSize.x - 20 || p.y > mViewSize.y - 30) continue;
            if (k-- > 0) continue;
            std::printf("vclick-layer-rock: %s at %.0f %.0f\n", w.addressOf(r).str().c_str(), double(p.x), double(p.y));
            clickAt(ImVec2(mViewPos.x + p.x, mViewPos.y + p.y), 0, 2);
            clicked = true;
        }
        check(clicked, "fewer rocks of layer " + arg(c, 0) + " in view");
    } else if (v == "expect-selected-address") {
        check(mSel.size() >= 1 && mSel.items().front().str() == arg(c, 0), "the selection is " + (mSel.empty() ? std::string("empty") : mSel.items().front().str()));
    } else if (v == "vclick-rock") {  // vclick-rock ADDRESS [mods]: a click on the pixel at the rock's centre
        const Address a = address(w, arg(c, 0));
        const long r = w.rowOf(a);
        check(r >= 0, a.str() + " is not drawn");
        bool front = false;
        const glm::vec2 p = project(glm::vec3(w.table().model[size_t(r)][3]), &front);
        check(front && p.x >= 0 && p.y >= 0 && p.x < mViewSize.x && p.y < mViewSize.y, a.str() + " is not in the view");
        std::printf("vclick-rock %s at %.0f %.0f\n", a.str().c_str(), double(p.x), double(p.y));
        clickAt(ImVec2(mViewPos.x + p.x, mViewPos.y + p.y), 0, 1);
    } else if (v == "vdrag") {
        // vdrag X0 Y0 X1 Y1 [left|right|middle] [mods...] [steps=N]
        int btn = 0, steps = 8;
        for (size_t i = 4; i < c.args.size(); ++i) {
            if (c.args[i] == "left" || c.args[i] == "right" || c.args[i] == "middle") btn = button(c.args[i]);
            if (c.args[i].rfind("steps=", 0) == 0) steps = std::max(1, std::stoi(c.args[i].substr(6)));
        }
        mods(4);
        dragFromTo(ImVec2(mViewPos.x + num(c, 0), mViewPos.y + num(c, 1)), ImVec2(mViewPos.x + num(c, 2), mViewPos.y + num(c, 3)), btn, steps);
    } else if (v == "key") {
        const int k = key::fromName(arg(c, 0));
        if (k < 0) throw Failure{2, "unknown key \"" + arg(c, 0) + "\""};
        mods(1);
        mIn.keys.insert(k);
        step();
        mIn.keys.erase(k);
        step();
        mIn.ctrl = mIn.shift = mIn.alt = false;
        step();
    } else if (v == "hold") {  // hold KEY FRAMES: a key held down (flying)
        const int k = key::fromName(arg(c, 0));
        if (k < 0) throw Failure{2, "unknown key \"" + arg(c, 0) + "\""};
        mIn.keys.insert(k);
        step(int(num(c, 1)));
        mIn.keys.erase(k);
        step();
    } else if (v == "scroll") {
        mIn.wheel = num(c, 0);
        step();
    } else if (v == "select") {
        std::vector<Address> as;
        for (const std::string& a : c.args) as.push_back(address(w, a));
        mSel.set(as);
        step();
    } else if (v == "select-layer-rocks") {
        mSel.set(rocksOfLayer(w, uint32_t(num(c, 0))));
        step();
    } else if (v == "deselect") {
        mSel.clear();
        step();
    } else if (v == "gizmo") {
        const std::string& m = arg(c, 0);
        mGizmo = m == "rotate" ? GizmoMode::Rotate : m == "scale" ? GizmoMode::Scale : GizmoMode::Translate;
        step();
    } else if (v == "space") {
        mLocal = arg(c, 0) == "local";
        step();
    } else if (v == "gizmo-drag") {  // gizmo-drag HANDLE DX DY [steps=N] [ctrl]
        const Handle h = handleNamed(arg(c, 0));
        check(!mSel.rocks().empty(), "gizmo-drag: no rock selected");
        const glm::vec2 at = handlePoint(h);
        int steps = 10;
        for (size_t i = 3; i < c.args.size(); ++i)
            if (c.args[i].rfind("steps=", 0) == 0) steps = std::max(1, std::stoi(c.args[i].substr(6)));
        mods(3);
        const ImVec2 a(mViewPos.x + at.x, mViewPos.y + at.y);
        check(hitGizmo(at) == h, "gizmo-drag: the handle " + arg(c, 0) + " is not under its point (" + std::to_string(at.x) + ", " + std::to_string(at.y) + ")");
        dragFromTo(a, ImVec2(a.x + num(c, 1), a.y + num(c, 2)), 0, steps);
    } else if (v == "camera") {  // camera EX EY EZ TX TY TZ
        Camera cam = mCam.toCamera();
        cam.position = glm::vec3(num(c, 0), num(c, 1), num(c, 2));
        cam.target = glm::vec3(num(c, 3), num(c, 4), num(c, 5));
        mCam = ViewCamera::fromCamera(cam);
        step();
    } else if (v == "camera-from") {
        const Camera* cam = w.scene().findCamera(arg(c, 0));
        check(cam != nullptr, "no camera " + arg(c, 0));
        mCam = ViewCamera::fromCamera(*cam);
        step();
    } else if (v == "frame-selection") {
        frameSelection();
        step();
    } else if (v == "frame-all") {
        frameAll();
        step();
    } else if (v == "bookmark") {
        bookmarkView();
        step();
    } else if (v == "set") {  // set ADDRESS VALUE... (as the inspector does)
        const Address a = address(w, arg(c, 0));
        Result<const Property*> p = propertyOf(a);
        if (!p) throw Failure{2, p.error()};
        const Edit e = setProperty(a, parseValue(*p, c, 1));
        must(tryEdit(e));
        step();
    } else if (v == "set-selected") {  // set-selected BLOCK PROPERTY VALUE... (the inspector, over the selection)
        const std::vector<Section> secs = sectionsFor(w, mSel.items());
        const std::string block = arg(c, 0) == "-" ? std::string() : arg(c, 0);
        bool done = false;
        for (const Section& s : secs) {
            if (blockName(s.block) != block) continue;
            if (arg(c, 1) == "preset") {
                must(tryEdit(setPresetField(s, arg(c, 2))));
                done = true;
                break;
            }
            if (const Property* p = s.table->find(arg(c, 1))) {
                must(tryEdit(setField(s, *p, parseValue(p, c, 2))));
                done = true;
                break;
            }
        }
        check(done, "set-selected: the selection has no " + arg(c, 0) + "/" + arg(c, 1));
        step();
    } else if (v == "rename-layer") {
        const Address a = address(w, "layers/" + arg(c, 0));
        must(tryEdit(setProperty(a.with("name"), arg(c, 1), "Rename layer")));
        step();
    } else if (v == "move-layer") {
        must(tryEdit(Edit{MoveLayer{uint32_t(num(c, 0)), size_t(num(c, 1))}, "Move layer"}));
        step();
    } else if (v == "undo" || v == "redo") {
        const int n = c.args.empty() ? 1 : int(num(c, 0));
        for (int i = 0; i < n; ++i) v == "undo" ? undo() : redo();
        step();
    } else if (v == "undo-all") {
        while (mDoc->history().canUndo()) undo();
        step();
    } else if (v == "redo-all") {
        while (mDoc->history().canRedo()) redo();
        step();
    } else if (v == "delete") {
        must(tryEdit(deleteRocks(w, mSel.rocks())));
        mSel.clear();
        step();
    } else if (v == "duplicate") {
        key::fromName("D");
        mIn.ctrl = true;
        mIn.keys.insert(key::D);
        step();
        mIn.keys.erase(key::D);
        mIn.ctrl = false;
        step();
    } else if (v == "screenshot") {  // screenshot PATH [W H [SAMPLES]]
        const int sw = c.args.size() >= 3 ? int(num(c, 1)) : int(mViewSize.x), sh = c.args.size() >= 3 ? int(num(c, 2)) : int(mViewSize.y);
        const int samples = c.args.size() >= 4 ? int(num(c, 3)) : viewportSamples();
        takeScreenshot(arg(c, 0), sw, sh, samples);
        check(fs::exists(arg(c, 0)), "no screenshot at " + arg(c, 0));
        step();
    } else if (v == "window-shot" || v == "panel-shot") {
        mShotCrop = ImVec4(0, 0, 0, 0);
        std::string path = arg(c, 0);
        if (v == "panel-shot") {
            path = arg(c, 1);
            bool found = false;
            for (const auto& [name, r] : mPanels)
                if (name == arg(c, 0)) mShotCrop = r, found = true;
            if (!found) throw Failure{2, "no panel \"" + arg(c, 0) + "\" (menu outliner inspector history viewport status)"};
        }
        mWindowShot = path;
        step();
        check(fs::exists(path), "no window shot at " + path);
    } else if (v == "measure") {  // measure orbit|still|fly FRAMES: wall-clock frame times
        const std::string& what = arg(c, 0);
        const int n = int(num(c, 1));
        mRealTimeScript = true;
        std::vector<double> frames, renders;
        int shadowMaps = 0, shelterMaps = 0;
        double triangles = 0;
        double stopToRefined = -1.0;
        const auto stop = std::chrono::steady_clock::now();
        if (what == "paint" || what == "play") {
            // paint: a brush stroke back and forth across the view's centre; play: playback.
            if (what == "paint") {
                setTool(Tool::Paint);
                mIn.mouse = ImVec2(mViewPos.x + mViewSize.x * 0.35f, mViewPos.y + mViewSize.y * 0.55f);
                step();
                mIn.buttons[0] = true;
            } else {
                setPlayhead(0.f);
                if (!mPlay.playing) togglePlay();
            }
            step();
            const long renders0 = mRenders;
            std::vector<double> changed;
            const auto start = std::chrono::steady_clock::now();
            for (int i = 0; i < n; ++i) {
                // Fast enough that every frame dabs (and so changes the world): the worst case.
                if (what == "paint") mIn.mouse.x += ((i / 30) % 2 ? -1.f : 1.f) * mViewSize.x * 0.012f;
                const auto t0 = std::chrono::steady_clock::now();
                mDabApplied = false;
                const long r0 = mRenders;
                step();
                frames.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
                renders.push_back(mRenderMs);
                if (mDabApplied && mRenders > r0) changed.push_back(frames.back());
                shadowMaps += mFrameStats.shadowRefreshed ? 1 : 0;
                shelterMaps += mFrameStats.shelterRefreshed;
            }
            if (what == "paint") {
                const Stats ch = stats(changed);
                std::printf("measure paint: %zu frames where a dab changed the rocks and the viewport redrew: mean %.1f ms, p90 %.1f, max %.1f (%.1f updates a second at the mean, %.1f at p90); ",
                            changed.size(), ch.mean, ch.p90, ch.max, ch.mean > 0 ? 1000.0 / ch.mean : 0.0, ch.p90 > 0 ? 1000.0 / ch.p90 : 0.0);
            }
            const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::printf("measure %s: the viewport updated %ld times in %.2f s (%.1f a second); ", what.c_str(), mRenders - renders0, secs, double(mRenders - renders0) / secs);
            if (what == "paint") {
                const int dabs = mStrokeStats.dabs;
                mIn.buttons[0] = false;
                step();
                std::printf("%d dabs, layer %u now %zu rocks; ", dabs, currentLayer(), layerRockCount(mDoc->world(), currentLayer()));
                setTool(Tool::Select);
            } else {
                std::printf("measure play: %d frames of the scene shown in %.2f s (%.1f fps; the scene runs at %.0f fps), %d shadow and %d shelter map renders; ", mPlayFrames, mPlayClock,
                            mPlayFrames / std::max(mPlayClock, 1e-6), double(mDoc->scene().timeline.fps), shadowMaps, shelterMaps);
                if (mPlay.playing) togglePlay();
            }
        } else if (what == "orbit" || what == "fly") {
            const bool unreal = mPrefs.navigation == Navigation::Unreal;
            mIn.mouse = ImVec2(mViewPos.x + mViewSize.x * 0.5f, mViewPos.y + mViewSize.y * 0.5f);
            step();
            const int btn = what == "fly" ? 1 : unreal ? 0 : 2;
            mIn.alt = what == "orbit" && unreal;
            mIn.buttons[btn] = true;
            if (what == "fly") mIn.keys.insert(key::W);
            step();
            for (int i = 0; i < n; ++i) {
                mIn.mouse.x += (i / 40) % 2 ? -6.f : 6.f;
                const auto t0 = std::chrono::steady_clock::now();
                step();
                frames.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
                renders.push_back(mRenderMs);
                shadowMaps += mFrameStats.shadowRefreshed ? 1 : 0;
                shelterMaps += mFrameStats.shelterRefreshed;
                triangles += double(mFrameStats.triangles) / n;
            }
            mIn.buttons[btn] = false;
            mIn.alt = false;
            mIn.keys.erase(key::W);
            // Let go: the time until the refined picture is on screen.
            const auto released = std::chrono::steady_clock::now();
            for (int i = 0; i < 400 && !mRefined; ++i) step();
            stopToRefined = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - released).count();
        } else {
            (void)stop;
            for (int i = 0; i < n; ++i) {
                mDirtyView = true;  // a still view redrawn in full (an edit, a time change)
                const auto t0 = std::chrono::steady_clock::now();
                step();
                frames.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
                renders.push_back(mRenderMs);
            }
        }
        mRealTimeScript = false;
        const Stats f = stats(frames), r = stats(renders);
        const RenderTarget* t = mShown;
        std::printf("measure %s: %d frames, viewport %dx%d (shown %dx%d, %d samples): frame mean %.1f ms, median %.1f, p90 %.1f, max %.1f; render mean %.1f ms",
                    what.c_str(), n, int(mViewSize.x), int(mViewSize.y), t ? t->width() : 0, t ? t->height() : 0, t ? t->samples() : 0, f.mean, f.median, f.p90, f.max, r.mean);
        std::printf("; last frame: rocks by LOD %zu/%zu/%zu, %zu terrain chunks, %d draw calls", mFrameStats.lodInstances[0], mFrameStats.lodInstances[1], mFrameStats.lodInstances[2], mFrameStats.terrainChunks, mFrameStats.drawCalls);
        if (stopToRefined >= 0) std::printf("; refined %.0f ms after letting go; %.2f M triangles a frame, %d shadow and %d shelter map renders", stopToRefined, triangles / 1e6, shadowMaps, shelterMaps);
        std::printf("\n");
        std::fflush(stdout);
    } else if (v == "tool") {  // tool select|paint|erase|deposit
        const std::string& t = arg(c, 0);
        if (t == "select") setTool(Tool::Select);
        else if (t == "paint") setTool(Tool::Paint);
        else if (t == "erase") setTool(Tool::Erase);
        else if (t == "deposit") setTool(Tool::Deposit);
        else throw Failure{2, "tool: \"" + t + "\" is not select, paint, erase or deposit"};
        step();
    } else if (v == "brush") {  // brush NAME VALUE ...: radius strength share falloff ignore-rules coverage preset mode layer
        for (size_t i = 0; i + 1 < c.args.size(); i += 2) {
            const std::string& k = c.args[i];
            if (k == "radius") mBrush.radius = num(c, i + 1);
            else if (k == "strength") mBrush.strength = num(c, i + 1);
            else if (k == "share") mBrush.eraseShare = num(c, i + 1);
            else if (k == "falloff") mBrush.falloff = num(c, i + 1);
            else if (k == "ignore-rules") mBrush.ignoreRules = c.args[i + 1] == "on" || c.args[i + 1] == "true";
            else if (k == "coverage") mBrush.coverage = num(c, i + 1);
            else if (k == "preset") mBrush.preset = c.args[i + 1];
            else if (k == "mode") mBrush.depositMode = c.args[i + 1] == "preset" ? DepositBrushMode::Preset : DepositBrushMode::Coverage;
            else if (k == "layer") mLayerChoice = uint32_t(num(c, i + 1)), mSel.clear();
            else throw Failure{2, "brush: unknown setting \"" + k + "\""};
        }
        if (c.args.size() % 2) throw Failure{2, "brush: settings come in NAME VALUE pairs"};
        step();
    } else if (v == "ground-stroke") {
        // ground-stroke X0 Z0 X1 Z1 [steps=N] [ctrl]: the left button dragged over the ground from
        // (x0, z0) to (x1, z1) (world metres), through the viewport as a user would.
        int steps = 12;
        for (size_t i = 4; i < c.args.size(); ++i)
            if (c.args[i].rfind("steps=", 0) == 0) steps = std::max(1, std::stoi(c.args[i].substr(6)));
        const Heightfield* T = w.terrain();
        check(T != nullptr, "the scene has no terrain");
        auto at = [&](float x, float z) {
            bool front = false;
            const glm::vec2 p = project(glm::vec3(x, T->height(x, z), z), &front);
            check(front && p.x >= 0 && p.y >= 0 && p.x < mViewSize.x && p.y < mViewSize.y, "ground-stroke: (" + std::to_string(x) + ", " + std::to_string(z) + ") is not in the view");
            return ImVec2(mViewPos.x + p.x, mViewPos.y + p.y);
        };
        mods(4);
        const glm::vec2 a(num(c, 0), num(c, 1)), b(num(c, 2), num(c, 3));
        mIn.mouse = at(a.x, a.y);
        step();
        mIn.buttons[0] = true;
        step();
        for (int k = 1; k <= steps; ++k) {
            const glm::vec2 p = a + (b - a) * (float(k) / float(steps));
            mIn.mouse = at(p.x, p.y);
            step();
        }
        mIn.buttons[0] = false;
        step();
        mIn.ctrl = mIn.shift = mIn.alt = false;
        step();
    } else if (v == "remember-count") {  // remember-count LAYER: the layer's rocks now (expect-added compares)
        mRemembered[arg(c, 0)] = layerRockCount(w, uint32_t(num(c, 0)));
    } else if (v == "expect-added") {  // expect-added LAYER MIN MAX: rocks added since remember-count
        const long now = long(layerRockCount(w, uint32_t(num(c, 0))));
        const long before = long(mRemembered[arg(c, 0)]);
        const long d = now - before;
        std::printf("expect-added: layer %s %ld -> %ld (%+ld)\n", arg(c, 0).c_str(), before, now, d);
        check(d >= long(num(c, 1)) && d <= long(num(c, 2)), "layer " + arg(c, 0) + " gained " + std::to_string(d) + " rocks, expected " + arg(c, 1) + " to " + arg(c, 2));
    } else if (v == "expect-none-in") {  // expect-none-in LAYER X Z R: no rock of the layer has its centre within R m of (x, z)
        const int li = w.scene().layerIndex(uint32_t(num(c, 0)));
        check(li >= 0, "no layer " + arg(c, 0));
        const glm::vec2 p(num(c, 1), num(c, 2));
        size_t n = 0;
        for (size_t k = w.scatter().layerBegin[size_t(li)]; k < w.scatter().layerBegin[size_t(li) + 1]; ++k)
            n += glm::length(glm::vec2(w.scatter().instances[k].position.x, w.scatter().instances[k].position.z) - p) < num(c, 3);
        check(n == 0, std::to_string(n) + " rocks of layer " + arg(c, 0) + " within " + arg(c, 3) + " m of (" + arg(c, 1) + ", " + arg(c, 2) + ")");
    } else if (v == "expect-rules") {  // expect-rules LAYER: every placed rock meets the layer's rules
        const std::vector<std::string> bad = ruleViolations(w, uint32_t(num(c, 0)));
        check(bad.empty(), std::to_string(bad.size()) + " rule violations, the first: " + (bad.empty() ? "" : bad.front()));
    } else if (v == "playhead") {  // playhead T
        mPlay.playing = false;
        setPlayhead(num(c, 0));
        step();
    } else if (v == "play") {  // play [SECONDS]: plays (the script's clock: 60 frames a second)
        if (!mPlay.playing) togglePlay();
        if (!c.args.empty()) step(int(std::lround(num(c, 0) / mDt)));
    } else if (v == "pause") {
        if (mPlay.playing) togglePlay();
        step();
    } else if (v == "loop") {
        mPlay.loop = arg(c, 0) == "on";
    } else if (v == "speed") {
        mPlay.speed = num(c, 0);
    } else if (v == "step-frames") {
        stepFrames(int(num(c, 0)));
        step();
    } else if (v == "expect-time") {  // expect-time T [TOL]
        const float tol = c.args.size() > 1 ? num(c, 1) : 1e-4f;
        check(std::fabs(w.time() - num(c, 0)) <= tol, "the playhead is at " + std::to_string(w.time()) + ", expected " + arg(c, 0));
    } else if (v == "expect-playing") {
        check(mPlay.playing == (arg(c, 0) == "yes"), std::string("playback is ") + (mPlay.playing ? "on" : "off"));
    } else if (v == "keyframe") {  // keyframe ADDRESS VALUE...: keys the value at the playhead (the inspector's key button)
        const Address a = address(w, arg(c, 0));
        Result<const Property*> p = propertyOf(a);
        if (!p) throw Failure{2, p.error()};
        const PropValue value = parseValue(*p, c, 1);
        const Timeline& tl = w.scene().timeline;
        must(tryTimeline(withKey(tl, w.scene(), a.str(), snapToFrame(tl, w.time()), value), "Key " + a.property));
        step();
    } else if (v == "spread") {  // spread ADDRESS FIELD DURATION [reverse]: the track's spread
        const Timeline& tl = w.scene().timeline;
        const int ti = trackIndex(tl, address(w, arg(c, 0)).str());
        check(ti >= 0, "no track on " + arg(c, 0));
        Timeline n = tl;
        Spread& sp = n.tracks[size_t(ti)].spread;
        bool found = false;
        for (const EnumName& e : spreadFieldNames())
            if (arg(c, 1) == e.name) sp.field = SpreadField(e.value), found = true;
        if (!found) throw Failure{2, "spread: \"" + arg(c, 1) + "\" is not a spread field"};
        sp.duration = num(c, 2);
        sp.reverse = c.args.size() > 3 && c.args[3] == "reverse";
        must(tryTimeline(n, "Spread"));
        mCurveTrack = ti;
        step();
    } else if (v == "delete-keys") {  // delete-keys ADDRESS: every key of its track (the track goes)
        const Timeline& tl = w.scene().timeline;
        const int ti = trackIndex(tl, address(w, arg(c, 0)).str());
        check(ti >= 0, "no track on " + arg(c, 0));
        std::vector<KeyRef> all;
        for (size_t k = 0; k < tl.tracks[size_t(ti)].keys.size(); ++k) all.push_back({size_t(ti), k});
        must(tryTimeline(withoutKeys(tl, all), "Delete keys"));
        step();
    } else if (v == "expect-keys") {  // expect-keys ADDRESS N
        const int ti = trackIndex(w.scene().timeline, address(w, arg(c, 0)).str());
        const size_t n = ti < 0 ? 0 : w.scene().timeline.tracks[size_t(ti)].keys.size();
        check(n == size_t(num(c, 1)), arg(c, 0) + " has " + std::to_string(n) + " keys, expected " + arg(c, 1));
    } else if (v == "expect-key-time") {  // expect-key-time ADDRESS INDEX SECONDS (to a thousandth)
        const int ti = trackIndex(w.scene().timeline, address(w, arg(c, 0)).str());
        check(ti >= 0, "no track on " + arg(c, 0));
        const std::vector<Key>& keys = w.scene().timeline.tracks[size_t(ti)].keys;
        check(size_t(num(c, 1)) < keys.size(), arg(c, 0) + " has " + std::to_string(keys.size()) + " keys");
        const float t = keys[size_t(num(c, 1))].time;
        check(std::fabs(t - num(c, 2)) < 1e-3f, arg(c, 0) + " key " + arg(c, 1) + " is at " + std::to_string(t) + " s, expected " + arg(c, 2));
    } else if (v == "drag-key") {  // drag-key ADDRESS INDEX SECONDS: drags a key in the timeline panel
        const int ti = trackIndex(w.scene().timeline, address(w, arg(c, 0)).str());
        check(ti >= 0, "no track on " + arg(c, 0));
        mTracksAll = true;
        mCurveView = false;
        mBottomTabRequest = 0;
        step(2);
        const std::vector<size_t> shown = tracksOf(w.scene().timeline, {}, true);
        mTlScroll = int(std::find(shown.begin(), shown.end(), size_t(ti)) - shown.begin());  // its row first
        step(2);
        const size_t row = size_t(std::find(shown.begin(), shown.end(), size_t(ti)) - shown.begin()) - size_t(mTlScroll);
        const Key& key = w.scene().timeline.tracks[size_t(ti)].keys.at(size_t(num(c, 1)));
        check(mTimelineKeyArea.z > 0, "the timeline panel is not shown");
        const TimeView view = resolvedView(mTlView, w.scene().timeline);  // the ruler may be zoomed
        const float span = view.t1 - view.t0;
        check(key.time >= view.t0 && key.time <= view.t1, "the key at " + std::to_string(key.time) + " s is out of the timeline's view");
        const float px = mTimelineKeyArea.x + (key.time - view.t0) / span * mTimelineKeyArea.z;
        const float py = mTimelineKeyArea.y + (float(row) + 0.5f) * ImGui::GetFrameHeight();
        const float dx = num(c, 2) / span * mTimelineKeyArea.z;
        dragFromTo(ImVec2(px, py), ImVec2(px + dx, py), 0, 10);
    } else if (v == "tab") {  // tab left outliner|presets, tab bottom timeline|history|messages|keys
        const std::string& where = arg(c, 0), &what = arg(c, 1);
        if (where == "left") mLeftTabRequest = what == "presets" ? 1 : 0;
        else mBottomTabRequest = what == "timeline" ? 0 : what == "history" ? 1 : what == "messages" ? 2 : 3;
        step(3);
    } else if (v == "overlay") {  // overlay none|spread|repetition
        const std::string& what = arg(c, 0);
        mOverlay = what == "spread" ? 1 : what == "repetition" ? 2 : 0;
        mDirtyView = true;
        step(2);
    } else if (v == "timeline-view") {  // timeline-view T0 T1 | all: the ruler's visible range
        mTlView = arg(c, 0) == "all" ? TimeView{} : resolvedView({num(c, 0), num(c, 1)}, w.scene().timeline);
        step(2);
    } else if (v == "curves") {
        mCurveView = arg(c, 0) == "on";
        step(2);
    } else if (v == "select-preset") {
        Address a = Address::of(ObjectKind::Preset);
        a.name = arg(c, 0);
        check(w.presets().find(a.name) != nullptr, "no preset " + a.name);
        mSel.set({a});
        step(2);
    } else if (v == "preset-duplicate") {
        must(tryEdit(*duplicatePresetEdit(w, arg(c, 0), arg(c, 1))));
        step();
    } else if (v == "preset-rename") {
        Result<Edit> e = renamePresetEdit(w, arg(c, 0), arg(c, 1));
        if (!e) throw Failure{1, e.error()};
        must(tryEdit(*e));
        step();
    } else if (v == "preset-delete") {
        Result<Edit> e = deletePresetEdit(w, arg(c, 0));
        if (!e) throw Failure{1, e.error()};
        must(tryEdit(*e));
        step();
    } else if (v == "preset-save") {
        must(mDoc->savePreset(arg(c, 0)));
        step();
    } else if (v == "preset-give") {  // preset-give NAME layer ID | selection
        if (arg(c, 1) == "layer") must(tryEdit(assignPresetEdit({Address::layer(uint32_t(num(c, 2)))}, arg(c, 0))));
        else must(tryEdit(assignPresetEdit(mSel.items(), arg(c, 0))));
        step();
    } else if (v == "expect-preset-refused") {  // expect-preset-refused delete NAME: the operation is refused with a message
        Result<Edit> e = deletePresetEdit(w, arg(c, 1));
        check(!e, "deleting " + arg(c, 1) + " was not refused");
        std::printf("refused: %s\n", e.error().c_str());
    } else if (v == "repetition") {  // repetition LAYER [remember]: prints the figure
        const RepetitionReport r = measureRepetition(w, uint32_t(num(c, 0)));
        std::printf("repetition: layer %s, %zu rocks: %.4f (%.1f%% over 0.5)\n", arg(c, 0).c_str(), r.rocks, double(r.figure), double(r.worstShare * 100.f));
        std::fflush(stdout);
        mRememberedFigure = r.figure;
    } else if (v == "decorrelate") {
        size_t n = 0;
        Edit e = decorrelate(w, uint32_t(num(c, 0)), c.args.size() > 1 ? num(c, 1) : 0.25f, 0.5f, &n);
        must(tryEdit(e));
        std::printf("decorrelate: %zu rocks changed\n", n);
        step();
    } else if (v == "expect-repetition-below") {  // expect-repetition-below LAYER FACTOR: the figure under FACTOR x the remembered one
        const RepetitionReport r = measureRepetition(w, uint32_t(num(c, 0)));
        std::printf("repetition: layer %s now %.4f (was %.4f)\n", arg(c, 0).c_str(), double(r.figure), double(mRememberedFigure));
        check(r.figure < mRememberedFigure * num(c, 1), "the repetition figure is " + std::to_string(r.figure) + ", not under " + arg(c, 1) + " x " + std::to_string(mRememberedFigure));
    } else if (v == "show") {  // show prefs|open|save-as|screenshot: the dialogs the menus open
        const std::string& what = arg(c, 0);
        if (what == "prefs") mShowPrefs = true;
        else if (what == "open") mBrowser.open("Open", mDoc->path(), {".json"}, false), mBrowserPurpose = 1;
        else if (what == "save-as") mBrowser.open("Save As", mDoc->path(), {".json"}, true), mBrowserPurpose = 2;
        else if (what == "screenshot") mShowShot = true;
        else throw Failure{2, "show: \"" + what + "\" is not prefs, open, save-as or screenshot"};
        step(2);
    } else if (v == "close-dialogs") {
        mShowPrefs = false;
        mBrowser = FileBrowser{};
        ImGui::ClearActiveID();
        step();
        mIn.keys.insert(key::Escape);
        step();
        mIn.keys.erase(key::Escape);
        step(2);
    } else if (v == "hang") {
        for (;;) step();
    } else if (v == "exit") {
        mExit = c.args.empty() ? 0 : int(num(c, 0));
        mQuit = true;
    }
    // Expectations
    else if (v == "expect-selected") {
        check(int(mSel.size()) == int(num(c, 0)), std::to_string(mSel.size()) + " selected, expected " + arg(c, 0));
    } else if (v == "expect-selected-kind") {
        for (const Address& a : mSel.items()) check((arg(c, 0) == "scattered") == (a.kind == ObjectKind::LayerInstance), a.str() + " is not " + arg(c, 0));
    } else if (v == "expect") {  // expect ADDRESS VALUE... [~TOL]
        const Address a = address(w, arg(c, 0));
        Result<const Property*> p = propertyOf(a);
        if (!p) throw Failure{2, p.error()};
        float tol = 1e-4f;
        ScriptCommand cc = c;
        if (!cc.args.empty() && cc.args.back().rfind("~", 0) == 0) tol = std::stof(cc.args.back().substr(1)), cc.args.pop_back();
        const PropValue want = parseValue(*p, cc, 1);
        Result<PropValue> got = readAddress(a, w.scene(), &w.presets());
        check(got && close(*got, want, tol), a.str() + " is " + (got ? formatValue(*got) : got.error()) + ", expected " + formatValue(want));
    } else if (v == "expect-pose") {  // expect-pose ADDRESS X Y Z [TOL]
        const Address a = address(w, arg(c, 0));
        Result<Pose> p = poseOf(w, a);
        check(bool(p), a.str() + ": " + (p ? "" : p.error()));
        const glm::vec3 want(num(c, 1), num(c, 2), num(c, 3));
        const float tol = c.args.size() > 4 ? num(c, 4) : 1e-3f;
        check(glm::length(p->position - want) <= tol, a.str() + " is at " + formatValue(p->position) + ", expected " + formatValue(want));
    } else if (v == "expect-moved") {  // expect-moved ADDRESS NAME MIN: moved at least MIN m since `remember-pose NAME`
        bool found = false;
        for (const auto& [n, text] : mSnapshots)
            if (n == "pose:" + arg(c, 1) + ":" + arg(c, 0)) {
                found = true;
                float x, y, z;
                std::sscanf(text.c_str(), "%f %f %f", &x, &y, &z);
                Result<Pose> p = poseOf(w, address(w, arg(c, 0)));
                check(bool(p), arg(c, 0) + " has no pose");
                const float d = glm::length(p->position - glm::vec3(x, y, z));
                check(d >= num(c, 2), arg(c, 0) + " moved " + std::to_string(d) + " m, expected at least " + arg(c, 2));
            }
        check(found, "no pose remembered as " + arg(c, 1));
    } else if (v == "remember-pose") {  // remember-pose ADDRESS NAME
        Result<Pose> p = poseOf(w, address(w, arg(c, 0)));
        check(bool(p), arg(c, 0) + " has no pose");
        char t[96];
        std::snprintf(t, sizeof t, "%.9g %.9g %.9g", double(p->position.x), double(p->position.y), double(p->position.z));
        mSnapshots.emplace_back("pose:" + arg(c, 1) + ":" + arg(c, 0), t);
    } else if (v == "expect-on-ground") {  // expect-on-ground ADDRESS [TOL]: its lowest point on the terrain
        const Address a = address(w, arg(c, 0));
        Result<Pose> p = poseOf(w, a);
        check(p && w.terrain(), a.str() + " has no pose or no terrain");
        const float ground = w.terrain()->height(p->position.x, p->position.z);
        const float lowest = p->position.y - restHeight(w, p->rotation, p->scale);
        const float tol = c.args.size() > 1 ? num(c, 1) : 0.05f;
        check(std::fabs(lowest - ground) <= tol, a.str() + ": its lowest point is " + std::to_string(lowest - ground) + " m from the ground");
    } else if (v == "expect-dirty") {
        check(mDoc->dirty() == (arg(c, 0) == "yes"), std::string("the document is ") + (mDoc->dirty() ? "dirty" : "clean"));
    } else if (v == "expect-history") {
        check(mDoc->history().undoSteps().size() == size_t(num(c, 0)), std::to_string(mDoc->history().undoSteps().size()) + " undo steps, expected " + arg(c, 0));
    } else if (v == "expect-history-label") {  // expect-history-label INDEX TEXT (1: the first step)
        const size_t i = size_t(num(c, 0));
        const auto& steps = mDoc->history().undoSteps();
        check(i >= 1 && i <= steps.size() && steps[i - 1].forward.label.rfind(arg(c, 1), 0) == 0,
              "step " + arg(c, 0) + " is \"" + (i >= 1 && i <= steps.size() ? steps[i - 1].forward.label : std::string("none")) + "\", expected \"" + arg(c, 1) + "...\"");
    } else if (v == "remember") {
        mSnapshots.emplace_back(arg(c, 0), serializeScene(w.scene()));
    } else if (v == "expect-same" || v == "expect-differs") {
        bool found = false;
        for (const auto& [n, text] : mSnapshots)
            if (n == arg(c, 0)) {
                found = true;
                const bool same = serializeScene(w.scene()) == text;
                check(same == (v == "expect-same"), std::string("the document ") + (same ? "equals" : "differs from") + " \"" + arg(c, 0) + "\"");
            }
        check(found, "nothing remembered as " + arg(c, 0));
    } else if (v == "expect-table-rebuilt") {
        check(w.table() == w.rebuiltTable(), "the instance table differs from one built from scratch");
    } else if (v == "expect-file" || v == "expect-no-file") {
        check(fs::exists(arg(c, 0)) == (v == "expect-file"), arg(c, 0) + (fs::exists(arg(c, 0)) ? " exists" : " does not exist"));
    } else if (v == "expect-count") {  // expect-count instances|layers|overrides:ID|cameras N
        const std::string& what = arg(c, 0);
        size_t n = 0;
        if (what == "instances") n = w.scene().instances.size();
        else if (what == "layers") n = w.scene().layers.size();
        else if (what == "cameras") n = w.scene().cameras.size();
        else if (what.rfind("overrides:", 0) == 0) {
            const int li = w.scene().layerIndex(uint32_t(std::stoul(what.substr(10))));
            n = li < 0 ? 0 : w.scene().layers[size_t(li)].overrides.size();
        } else if (what.rfind("placed:", 0) == 0) {
            const int li = w.scene().layerIndex(uint32_t(std::stoul(what.substr(7))));
            n = li < 0 ? 0 : w.scatter().stats[size_t(li)].placed;
        } else throw Failure{2, "expect-count: unknown \"" + what + "\""};
        check(n == size_t(num(c, 1)), what + " is " + std::to_string(n) + ", expected " + arg(c, 1));
    } else if (v == "expect-gizmo") {
        const std::string& m = arg(c, 0);
        const GizmoMode want = m == "rotate" ? GizmoMode::Rotate : m == "scale" ? GizmoMode::Scale : GizmoMode::Translate;
        check(mGizmo == want, "the gizmo is not in " + m + " mode");
    } else if (v == "expect-camera-moved") {  // since remember-camera
        bool found = false;
        for (const auto& [n, text] : mSnapshots)
            if (n == "camera") {
                found = true;
                float x, y, z;
                std::sscanf(text.c_str(), "%f %f %f", &x, &y, &z);
                check(glm::length(mCam.eye() - glm::vec3(x, y, z)) > 0.01f, "the camera did not move");
            }
        check(found, "no remember-camera before");
    } else if (v == "remember-camera") {
        char t[96];
        const glm::vec3 e = mCam.eye();
        std::snprintf(t, sizeof t, "%.9g %.9g %.9g", double(e.x), double(e.y), double(e.z));
        mSnapshots.erase(std::remove_if(mSnapshots.begin(), mSnapshots.end(), [](const auto& s) { return s.first == "camera"; }), mSnapshots.end());
        mSnapshots.emplace_back("camera", t);
    } else {
        throw Failure{2, "unknown command \"" + v + "\""};
    }
    return okStatus();
}

int App::runScript() {
    Result<std::vector<ScriptCommand>> cmds = loadScript(mOpt.script);
    if (!cmds) {
        std::fprintf(stderr, "error: %s\n", cmds.error().c_str());
        return 2;
    }
    mDt = 1.0 / 30.0;
    mIn.mouse = ImVec2(-1, -1);
    step(3);  // the first frames lay the panels out
    for (const ScriptCommand& c : *cmds) {
        try {
            (void)execute(c);
        } catch (const Failure& f) {
            std::fprintf(stderr, "%s:%d: %s: %s\n", mOpt.script.c_str(), c.line, c.verb.c_str(), f.message.c_str());
            if (mDoc) mDoc->cancelBackground();
            return f.status;
        }
        if (mQuit) break;
    }
    if (mDoc) mDoc->cancelBackground();
    return mExit;
}

}  // namespace scree::editor
