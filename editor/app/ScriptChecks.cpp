// The script's checks: the document (values, poses, history, files), the view and the tools,
// the timeline and the authoring tools.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "../core/CommandHelpers.h"
#include "../core/PresetOps.h"
#include "../core/Repetition.h"
#include "ScriptRunner.h"

namespace scree::editor {

namespace fs = std::filesystem;

namespace {
void check(bool ok, const std::string& what) {
    if (!ok) throw ScriptRunner::Failure{1, what};
}
bool close(const PropValue& a, const PropValue& b, float tol) {
    if (a.index() != b.index()) return false;
    if (const float* x = std::get_if<float>(&a)) return std::fabs(*x - std::get<float>(b)) <= tol;
    if (const glm::vec3* x = std::get_if<glm::vec3>(&a)) return glm::all(glm::lessThanEqual(glm::abs(*x - std::get<glm::vec3>(b)), glm::vec3(tol)));
    if (const glm::vec2* x = std::get_if<glm::vec2>(&a)) return glm::all(glm::lessThanEqual(glm::abs(*x - std::get<glm::vec2>(b)), glm::vec2(tol)));
    return sameValue(a, b);
}
glm::vec3 vec3Of(const std::string& text) {
    float x = 0, y = 0, z = 0;
    std::sscanf(text.c_str(), "%f %f %f", &x, &y, &z);
    return {x, y, z};
}
}  // namespace

bool ScriptRunner::documentCheck(const ScriptCommand& c) {
    const World& w = mS.world();
    const std::string& v = c.verb;
    if (v == "expect") {  // expect ADDRESS VALUE... [~TOL]
        const Address a = address(arg(c, 0));
        Result<const Property*> p = propertyOf(a);
        if (!p) throw Failure{2, p.error()};
        float tol = 1e-4f;
        CommandArgs args = c.args;
        if (!args.empty() && args.back().rfind("~", 0) == 0) tol = std::stof(args.back().substr(1)), args.pop_back();
        Result<PropValue> want = cmd::parseValue(*p, args, 1);
        if (!want) throw Failure{2, want.error()};
        Result<PropValue> got = readAddress(a, w.scene(), &w.presets());
        check(got && close(*got, *want, tol), a.str() + " is " + (got ? formatValue(*got) : got.error()) + ", expected " + formatValue(*want));
    } else if (v == "expect-pose") {  // expect-pose ADDRESS X Y Z [TOL]
        const Address a = address(arg(c, 0));
        Result<Pose> p = poseOf(w, a);
        check(bool(p), a.str() + ": " + (p ? "" : p.error()));
        const glm::vec3 want(num(c, 1), num(c, 2), num(c, 3));
        const float tol = c.args.size() > 4 ? num(c, 4) : 1e-3f;
        check(glm::length(p->position - want) <= tol, a.str() + " is at " + formatValue(p->position) + ", expected " + formatValue(want));
    } else if (v == "expect-moved") {  // expect-moved ADDRESS NAME MIN: moved at least MIN m since `remember-pose NAME`
        const glm::vec3 before = vec3Of(snapshot("pose:" + arg(c, 1) + ":" + arg(c, 0)));
        Result<Pose> p = poseOf(w, address(arg(c, 0)));
        check(bool(p), arg(c, 0) + " has no pose");
        const float d = glm::length(p->position - before);
        check(d >= num(c, 2), arg(c, 0) + " moved " + std::to_string(d) + " m, expected at least " + arg(c, 2));
    } else if (v == "expect-on-ground") {  // expect-on-ground ADDRESS [TOL]: its lowest point on the terrain
        const Address a = address(arg(c, 0));
        Result<Pose> p = poseOf(w, a);
        check(p && w.terrain(), a.str() + " has no pose or no terrain");
        const float ground = w.terrain()->height(p->position.x, p->position.z);
        const float lowest = p->position.y - restHeight(w, p->rotation, p->scale, assetOfRock(w, a));
        const float tol = c.args.size() > 1 ? num(c, 1) : 0.05f;
        check(std::fabs(lowest - ground) <= tol, a.str() + ": its lowest point is " + std::to_string(lowest - ground) + " m from the ground");
    } else if (v == "expect-dirty") {
        check(mS.document().dirty() == (arg(c, 0) == "yes"), std::string("the document is ") + (mS.document().dirty() ? "dirty" : "clean"));
    } else if (v == "expect-history") {
        const size_t n = mS.document().history().undoSteps().size();
        check(n == size_t(num(c, 0)), std::to_string(n) + " undo steps, expected " + arg(c, 0));
    } else if (v == "expect-history-label") {  // expect-history-label INDEX TEXT (1: the first step)
        const size_t i = size_t(num(c, 0));
        const auto& steps = mS.document().history().undoSteps();
        check(i >= 1 && i <= steps.size() && steps[i - 1].forward.label.rfind(arg(c, 1), 0) == 0,
              "step " + arg(c, 0) + " is \"" + (i >= 1 && i <= steps.size() ? steps[i - 1].forward.label : std::string("none")) + "\", expected \"" + arg(c, 1) + "...\"");
    } else if (v == "expect-same" || v == "expect-differs") {
        const bool same = serializeScene(w.scene()) == snapshot(arg(c, 0));
        check(same == (v == "expect-same"), std::string("the document ") + (same ? "equals" : "differs from") + " \"" + arg(c, 0) + "\"");
    } else if (v == "expect-table-rebuilt") {
        check(w.table() == w.rebuiltTable(), "the instance table differs from one built from scratch");
    } else if (v == "expect-file" || v == "expect-no-file") {
        check(fs::exists(arg(c, 0)) == (v == "expect-file"), arg(c, 0) + (fs::exists(arg(c, 0)) ? " exists" : " does not exist"));
    } else if (v == "expect-count") {  // expect-count instances|layers|cameras|overrides:ID|placed:ID N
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
        } else {
            throw Failure{2, "expect-count: unknown \"" + what + "\""};
        }
        check(n == size_t(num(c, 1)), what + " is " + std::to_string(n) + ", expected " + arg(c, 1));
    } else if (v == "expect-recovery") {
        check(mS.ui.recoveryOffered == (arg(c, 0) == "yes"), std::string("a recovery was ") + (mS.ui.recoveryOffered ? "" : "not ") + "offered");
    } else if (v == "expect-message" || v == "expect-status") {  // expect-message TEXT: a message holds it (its count: xN)
        std::string text;
        for (const std::string& a : c.args) text += (text.empty() ? "" : " ") + a;
        bool found = false;
        if (v == "expect-status") found = mS.statusShown() && mS.statusText().find(text) != std::string::npos;
        for (const Message& m : mS.messages()) found = found || (v == "expect-message" && (m.text + (m.count > 1 ? " x" + std::to_string(m.count) : "")).find(text) != std::string::npos);
        check(found, "no " + std::string(v == "expect-status" ? "status" : "message") + " \"" + text + "\"");
    } else {
        return false;
    }
    return true;
}

bool ScriptRunner::viewCheck(const ScriptCommand& c) {
    const World& w = mS.world();
    const std::string& v = c.verb;
    if (v == "expect-selected") {
        check(int(mS.selection.size()) == int(num(c, 0)), std::to_string(mS.selection.size()) + " selected, expected " + arg(c, 0));
    } else if (v == "expect-selected-kind") {
        for (const Address& a : mS.selection.items()) check((arg(c, 0) == "scattered") == (a.kind == ObjectKind::LayerInstance), a.str() + " is not " + arg(c, 0));
    } else if (v == "expect-selected-address") {
        check(mS.selection.size() >= 1 && mS.selection.items().front().str() == arg(c, 0),
              "the selection is " + (mS.selection.empty() ? std::string("empty") : mS.selection.items().front().str()));
    } else if (v == "expect-gizmo") {
        const std::string& m = arg(c, 0);
        const GizmoMode want = m == "rotate" ? GizmoMode::Rotate : m == "scale" ? GizmoMode::Scale : GizmoMode::Translate;
        check(mS.view.gizmo == want, "the gizmo is not in " + m + " mode");
    } else if (v == "expect-camera-moved") {  // since remember-camera
        check(glm::length(mS.camera.eye() - vec3Of(snapshot("camera"))) > 0.01f, "the camera did not move");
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
    } else if (v == "expect-preset-refused") {  // expect-preset-refused delete NAME: the operation is refused with a message
        const std::string why = mApp.commands().whyNot("preset.delete", mS, {arg(c, 1)});
        Result<Edit> e = deletePresetEdit(w, arg(c, 1));
        check(!why.empty() || !e, "deleting " + arg(c, 1) + " was not refused");
        std::printf("refused: %s\n", e ? why.c_str() : e.error().c_str());
    } else if (v == "expect-repetition-below") {  // expect-repetition-below LAYER FACTOR: the figure under FACTOR x the one printed last
        const RepetitionReport r = measureRepetition(w, uint32_t(num(c, 0)));
        std::printf("repetition: layer %s now %.4f (was %.4f)\n", arg(c, 0).c_str(), double(r.figure), double(mFigure));
        check(r.figure < mFigure * num(c, 1), "the repetition figure is " + std::to_string(r.figure) + ", not under " + arg(c, 1) + " x " + std::to_string(mFigure));
    } else {
        return false;
    }
    return true;
}

bool ScriptRunner::timelineCheck(const ScriptCommand& c) {
    const World& w = mS.world();
    const std::string& v = c.verb;
    if (v == "expect-time") {  // expect-time T [TOL]
        const float tol = c.args.size() > 1 ? num(c, 1) : 1e-4f;
        check(std::fabs(w.time() - num(c, 0)) <= tol, "the playhead is at " + std::to_string(w.time()) + ", expected " + arg(c, 0));
    } else if (v == "expect-playing") {
        check(mS.timeline.play.playing == (arg(c, 0) == "yes"), std::string("playback is ") + (mS.timeline.play.playing ? "on" : "off"));
    } else if (v == "expect-keys") {  // expect-keys ADDRESS N
        const int ti = trackIndex(w.scene().timeline, address(arg(c, 0)).str());
        const size_t n = ti < 0 ? 0 : w.scene().timeline.tracks[size_t(ti)].keys.size();
        check(n == size_t(num(c, 1)), arg(c, 0) + " has " + std::to_string(n) + " keys, expected " + arg(c, 1));
    } else if (v == "expect-key-time") {  // expect-key-time ADDRESS INDEX SECONDS (to a thousandth)
        const int ti = trackIndex(w.scene().timeline, address(arg(c, 0)).str());
        check(ti >= 0, "no track on " + arg(c, 0));
        const std::vector<Key>& keys = w.scene().timeline.tracks[size_t(ti)].keys;
        check(size_t(num(c, 1)) < keys.size(), arg(c, 0) + " has " + std::to_string(keys.size()) + " keys");
        const float t = keys[size_t(num(c, 1))].time;
        check(std::fabs(t - num(c, 2)) < 1e-3f, arg(c, 0) + " key " + arg(c, 1) + " is at " + std::to_string(t) + " s, expected " + arg(c, 2));
    } else {
        return false;
    }
    return true;
}

}  // namespace scree::editor
