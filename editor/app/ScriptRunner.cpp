// The script's run, its actions (commands by id) and the session's verbs (ScriptRunner.h).
#include "ScriptRunner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <imgui_internal.h>  // ClearActiveID
#include <thread>

#include "../core/Repetition.h"
#include "../core/ScriptVerbs.h"

namespace scree::editor {

namespace {
// The frames an action's verb lets pass after it ran (as the editor's scripts have always had it:
// expectations of time depend on them).
int framesAfter(const std::string& verb) {
    static const std::map<std::string, int> frames = {{"quit", 2}, {"answer", 2}, {"recover", 2}, {"discard-recovery", 2}, {"show", 2}, {"duplicate", 2},
                                                      {"tab", 3}, {"overlay", 2}, {"timeline-view", 2}, {"curves", 2}, {"select-preset", 2}, {"autosave", 0},
                                                      {"prefs", 0}, {"loop", 0}, {"speed", 0}, {"play", 0}, {"run", 1}};
    auto it = frames.find(verb);
    return it == frames.end() ? 1 : it->second;
}
}  // namespace

float ScriptRunner::num(const ScriptCommand& c, size_t i) {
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

const std::string& ScriptRunner::arg(const ScriptCommand& c, size_t i) {
    if (i >= c.args.size()) throw Failure{2, "argument " + std::to_string(i + 1) + " is missing"};
    return c.args[i];
}

int ScriptRunner::steps(const ScriptCommand& c, size_t from, int fallback) {
    for (size_t i = from; i < c.args.size(); ++i)
        if (c.args[i].rfind("steps=", 0) == 0) return std::max(1, std::stoi(c.args[i].substr(6)));
    return fallback;
}

Address ScriptRunner::address(const std::string& text) const {
    Result<Address> a = mS.world().resolve(text);
    if (!a) throw Failure{2, a.error()};
    return *a;
}

std::string ScriptRunner::snapshot(const std::string& name) const {
    for (const auto& [n, text] : mSnapshots)
        if (n == name) return text;
    throw Failure{1, "nothing remembered as " + name};
}

void ScriptRunner::step(int frames) {
    for (int i = 0; i < frames && !mS.quit; ++i) mApp.frame();
}

ImVec2 ScriptRunner::viewport(float x, float y) const {
    const glm::vec2 o = mApp.viewport().position();
    return ImVec2(o.x + x, o.y + y);
}

void ScriptRunner::action(const ScriptCommand& c) {
    Result<CommandCall> call = actionFor(c);
    if (!call) throw Failure{2, call.error()};
    const CommandRegistry& r = mApp.commands();
    if (!r.find(call->command)) throw Failure{2, "no command \"" + call->command + "\""};
    const bool all = call->repeat < 0;
    for (int i = 0; all || i < call->repeat; ++i) {
        if (all && !r.whyNot(call->command, mS, call->args).empty()) break;
        if (Status st = r.run(call->command, mS, call->args); !st) throw Failure{c.verb == "open" ? 2 : 1, st.error()};
    }
    if (c.verb == "play" && !c.args.empty()) step(int(std::lround(num(c, 0) / mApp.dt)));
    step(framesAfter(c.verb));
}

bool ScriptRunner::sessionVerb(const ScriptCommand& c) {
    const std::string& v = c.verb;
    if (v == "wait") step(int(num(c, 0)));
    else if (v == "settle") {
        for (int i = 0; i < 2000 && (mS.document().busy() || !mApp.viewport().refined() || mS.view.dirty); ++i) {
            if (mS.document().busy()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
            step();
        }
        step(2);
    } else if (v == "print") {
        std::string t;
        for (const std::string& a : c.args) t += (t.empty() ? "" : " ") + a;
        std::printf("%s\n", t.c_str());
        std::fflush(stdout);
    } else if (v == "hang") {
        for (;;) step();
    } else if (v == "exit") {
        mExit = c.args.empty() ? 0 : int(num(c, 0));
        mS.quit = true;
    } else if (v == "measure") {
        measure(c);
    } else if (v == "remember") {
        mSnapshots.emplace_back(arg(c, 0), serializeScene(mS.scene()));
    } else if (v == "remember-pose") {  // remember-pose ADDRESS NAME
        Result<Pose> p = poseOf(mS.world(), address(arg(c, 0)));
        if (!p) throw Failure{1, arg(c, 0) + " has no pose"};
        char t[96];
        std::snprintf(t, sizeof t, "%.9g %.9g %.9g", double(p->position.x), double(p->position.y), double(p->position.z));
        mSnapshots.emplace_back("pose:" + arg(c, 1) + ":" + arg(c, 0), t);
    } else if (v == "remember-camera") {
        char t[96];
        const glm::vec3 e = mS.camera.eye();
        std::snprintf(t, sizeof t, "%.9g %.9g %.9g", double(e.x), double(e.y), double(e.z));
        mSnapshots.erase(std::remove_if(mSnapshots.begin(), mSnapshots.end(), [](const auto& s) { return s.first == "camera"; }), mSnapshots.end());
        mSnapshots.emplace_back("camera", t);
    } else if (v == "remember-count") {  // remember-count LAYER: the layer's rocks now (expect-added compares)
        mRemembered[arg(c, 0)] = layerRockCount(mS.world(), uint32_t(num(c, 0)));
    } else if (v == "repetition") {  // repetition LAYER: prints the figure (expect-repetition-below compares)
        const RepetitionReport r = measureRepetition(mS.world(), uint32_t(num(c, 0)));
        std::printf("repetition: layer %s, %zu rocks: %.4f (%.1f%% over 0.5)\n", arg(c, 0).c_str(), r.rocks, double(r.figure), double(r.worstShare * 100.f));
        std::fflush(stdout);
        mFigure = r.figure;
    } else if (v == "window-shot" || v == "panel-shot") {
        mApp.shotCrop = ImVec4(0, 0, 0, 0);
        std::string path = arg(c, 0);
        if (v == "panel-shot") {
            path = arg(c, 1);
            bool found = false;
            for (const auto& [name, rect] : mApp.panels)
                if (name == arg(c, 0)) mApp.shotCrop = rect, found = true;
            if (!found) throw Failure{2, "no panel \"" + arg(c, 0) + "\" (menu outliner inspector history viewport status)"};
        }
        mApp.windowShot = path;
        step();
        if (!std::filesystem::exists(path)) throw Failure{1, "no window shot at " + path};
    } else if (v == "close-dialogs") {
        mApp.dialogs().closeAll();
        ImGui::ClearActiveID();
        step();
        mApp.input.keys.insert(key::Escape);
        step();
        mApp.input.keys.erase(key::Escape);
        step(2);
    } else {
        return false;
    }
    return true;
}

void ScriptRunner::execute(const ScriptCommand& c) {
    const ScriptVerb* v = findVerb(c.verb);
    if (!v) throw Failure{2, "unknown command \"" + c.verb + "\""};
    switch (v->family) {
        case VerbFamily::Action: return action(c);
        case VerbFamily::Input:
            if (pointerInput(c) || targetedInput(c)) return;
            break;
        case VerbFamily::Session:
            if (sessionVerb(c)) return;
            break;
        case VerbFamily::Check:
            if (documentCheck(c) || viewCheck(c) || timelineCheck(c)) return;
            break;
    }
    throw Failure{2, "unknown command \"" + c.verb + "\""};
}

int ScriptRunner::run(const std::string& path) {
    Result<std::vector<ScriptCommand>> cmds = loadScript(path);
    if (!cmds) {
        std::fprintf(stderr, "error: %s\n", cmds.error().c_str());
        return 2;
    }
    mApp.dt = 1.0 / 30.0;
    mApp.input.mouse = ImVec2(-1, -1);
    step(3);  // the first frames lay the panels out
    for (const ScriptCommand& c : *cmds) {
        try {
            execute(c);
        } catch (const Failure& f) {
            std::fprintf(stderr, "%s:%d: %s: %s\n", path.c_str(), c.line, c.verb.c_str(), f.message.c_str());
            mS.document().cancelBackground();
            return f.status;
        }
        if (mS.quit) break;
    }
    mS.document().cancelBackground();
    return mExit;
}

}  // namespace scree::editor
