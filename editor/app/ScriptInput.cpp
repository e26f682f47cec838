// The script's input verbs: the mouse, keys and text as a user's hands give them, and the drags
// aimed at something (a rock's pixel, a gizmo handle, the ground, a key in the timeline).
#include <cmath>
#include <cstdio>

#include "../core/Gizmo.h"
#include "ScriptRunner.h"

namespace scree::editor {

namespace {
int button(const std::string& b) {
    if (b == "left") return 0;
    if (b == "right") return 1;
    if (b == "middle") return 2;
    throw ScriptRunner::Failure{2, "\"" + b + "\" is not left, right or middle"};
}
}  // namespace

void ScriptRunner::mods(const ScriptCommand& c, size_t from) {
    App::Injected& in = mApp.input;
    in.ctrl = in.shift = in.alt = false;
    for (size_t i = from; i < c.args.size(); ++i) {
        if (c.args[i] == "ctrl") in.ctrl = true;
        else if (c.args[i] == "shift") in.shift = true;
        else if (c.args[i] == "alt") in.alt = true;
    }
}

void ScriptRunner::clickAt(ImVec2 p, int b, const ScriptCommand& c, size_t modsFrom) {
    App::Injected& in = mApp.input;
    mods(c, modsFrom);
    in.mouse = p;
    step();
    in.buttons[b] = true;
    step();
    in.buttons[b] = false;
    step();
    in.ctrl = in.shift = in.alt = false;
    step();
}

void ScriptRunner::dragFromTo(ImVec2 a, ImVec2 b, int btn, int n) {
    App::Injected& in = mApp.input;
    in.mouse = a;
    step();
    in.buttons[btn] = true;
    step();
    for (int k = 1; k <= n; ++k) {
        const float t = float(k) / float(n);
        in.mouse = ImVec2(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t);
        step();
    }
    in.buttons[btn] = false;
    step();
    in.ctrl = in.shift = in.alt = false;
    step();
}

bool ScriptRunner::pointerInput(const ScriptCommand& c) {
    App::Injected& in = mApp.input;
    const std::string& v = c.verb;
    if (v == "mouse" || v == "vmouse") {
        in.mouse = v == "vmouse" ? viewport(num(c, 0), num(c, 1)) : ImVec2(num(c, 0), num(c, 1));
        step();
    } else if (v == "press" || v == "release") {
        in.buttons[button(arg(c, 0))] = v == "press";
        step();
    } else if (v == "click" || v == "vclick") {
        clickAt(v == "vclick" ? viewport(num(c, 0), num(c, 1)) : ImVec2(num(c, 0), num(c, 1)), 0, c, 2);
    } else if (v == "vdrag") {  // vdrag X0 Y0 X1 Y1 [left|right|middle] [mods...] [steps=N]
        int btn = 0;
        for (size_t i = 4; i < c.args.size(); ++i)
            if (c.args[i] == "left" || c.args[i] == "right" || c.args[i] == "middle") btn = button(c.args[i]);
        mods(c, 4);
        dragFromTo(viewport(num(c, 0), num(c, 1)), viewport(num(c, 2), num(c, 3)), btn, steps(c, 4, 8));
    } else if (v == "key") {
        const int k = key::fromName(arg(c, 0));
        if (k < 0 || k >= 512) throw Failure{2, "unknown key \"" + arg(c, 0) + "\""};
        mods(c, 1);
        in.keys.insert(k);
        step();
        in.keys.erase(k);
        step();
        in.ctrl = in.shift = in.alt = false;
        step();
    } else if (v == "hold") {  // hold KEY FRAMES: a key held down (flying)
        const int k = key::fromName(arg(c, 0));
        if (k < 0 || k >= 512) throw Failure{2, "unknown key \"" + arg(c, 0) + "\""};
        in.keys.insert(k);
        step(int(num(c, 1)));
        in.keys.erase(k);
        step();
    } else if (v == "scroll") {
        in.wheel = num(c, 0);
        step();
    } else if (v == "type") {  // type TEXT: characters into the focused text field
        in.text = arg(c, 0);
        step(2);
    } else if (v == "palette") {  // palette TEXT: the palette's chord, the text, Enter
        const std::vector<const Binding*> none;
        KeyChord chord;
        for (const Binding& b : mS.keymap.bindings())
            if (b.command == "palette.open") chord = b.chord;
        if (!chord.valid()) throw Failure{1, "the palette has no key"};
        in.ctrl = chord.mods & mods::Ctrl, in.shift = chord.mods & mods::Shift, in.alt = chord.mods & mods::Alt;
        in.keys.insert(chord.key);
        step();
        in.keys.erase(chord.key);
        in.ctrl = in.shift = in.alt = false;
        step(2);
        if (!mApp.dialogs().paletteOpen()) throw Failure{1, "the palette did not open on " + chordText(chord)};
        std::string text;
        for (size_t i = 0; i < c.args.size(); ++i) text += (i ? " " : "") + c.args[i];
        in.text = text;
        step(2);
        in.keys.insert(key::Enter);
        step();
        in.keys.erase(key::Enter);
        step(2);
    } else {
        return false;
    }
    return true;
}

bool ScriptRunner::targetedInput(const ScriptCommand& c) {
    App::Injected& in = mApp.input;
    const World& w = mS.world();
    ViewportPanel& vp = mApp.viewport();
    const glm::vec2 size = vp.size();
    const std::string& v = c.verb;
    if (v == "vclick-layer-rock") {  // vclick-layer-rock LAYER N [mods]: clicks the N-th of the layer's rocks whose centre is in view
        const int li = w.scene().layerIndex(uint32_t(num(c, 0)));
        if (li < 0) throw Failure{1, "no layer " + arg(c, 0)};
        int k = int(num(c, 1));
        bool clicked = false;
        for (size_t r = w.table().layerBegin[size_t(li)]; r < w.table().layerBegin[size_t(li) + 1] && !clicked; ++r) {
            bool front = false;
            const glm::vec2 p = vp.project(glm::vec3(w.table().model[r][3]), &front);
            if (!front || p.x < 20 || p.y < 40 || p.x > size.x - 20 || p.y > size.y - 30) continue;
            if (k-- > 0) continue;
            std::printf("vclick-layer-rock: %s at %.0f %.0f\n", w.addressOf(r).str().c_str(), double(p.x), double(p.y));
            clickAt(viewport(p.x, p.y), 0, c, 2);
            clicked = true;
        }
        if (!clicked) throw Failure{1, "fewer rocks of layer " + arg(c, 0) + " in view"};
    } else if (v == "vclick-rock") {  // vclick-rock ADDRESS [mods]: a click on the pixel at the rock's centre
        const Address a = address(arg(c, 0));
        const long r = w.rowOf(a);
        if (r < 0) throw Failure{1, a.str() + " is not drawn"};
        bool front = false;
        const glm::vec2 p = vp.project(glm::vec3(w.table().model[size_t(r)][3]), &front);
        if (!(front && p.x >= 0 && p.y >= 0 && p.x < size.x && p.y < size.y)) throw Failure{1, a.str() + " is not in the view"};
        std::printf("vclick-rock %s at %.0f %.0f\n", a.str().c_str(), double(p.x), double(p.y));
        clickAt(viewport(p.x, p.y), 0, c, 1);
    } else if (v == "gizmo-drag") {  // gizmo-drag HANDLE DX DY [steps=N] [ctrl]
        const Handle h = handleNamed(arg(c, 0));
        if (h == Handle::None) throw Failure{2, "\"" + arg(c, 0) + "\" is not a gizmo handle (x y z xy xz yz ground rx ry rz sx sy sz s)"};
        if (mS.selection.rocks().empty()) throw Failure{1, "gizmo-drag: no rock selected"};
        const GizmoView gv = vp.gizmoView();
        const GizmoFrame f = gizmoFrame(w, mS.selection.rocks(), mS.view.local, gv);
        const glm::vec2 at = handlePoint(h, f, gv);
        mods(c, 3);
        if (hitGizmo(mS.view.gizmo, f, gv, at) != h)
            throw Failure{1, "gizmo-drag: the handle " + arg(c, 0) + " is not under its point (" + std::to_string(at.x) + ", " + std::to_string(at.y) + ")"};
        const ImVec2 a = viewport(at.x, at.y);
        dragFromTo(a, ImVec2(a.x + num(c, 1), a.y + num(c, 2)), 0, steps(c, 3, 10));
    } else if (v == "ground-stroke") {
        // ground-stroke X0 Z0 X1 Z1 [steps=N] [ctrl]: the left button dragged over the ground from
        // (x0, z0) to (x1, z1) (world metres), through the viewport as a user would.
        const Heightfield* T = w.terrain();
        if (!T) throw Failure{1, "the scene has no terrain"};
        auto at = [&](float x, float z) {
            bool front = false;
            const glm::vec2 p = vp.project(glm::vec3(x, T->height(x, z), z), &front);
            if (!(front && p.x >= 0 && p.y >= 0 && p.x < size.x && p.y < size.y))
                throw Failure{1, "ground-stroke: (" + std::to_string(x) + ", " + std::to_string(z) + ") is not in the view"};
            return viewport(p.x, p.y);
        };
        mods(c, 4);
        const int n = steps(c, 4, 12);
        const glm::vec2 a(num(c, 0), num(c, 1)), b(num(c, 2), num(c, 3));
        in.mouse = at(a.x, a.y);
        step();
        in.buttons[0] = true;
        step();
        for (int k = 1; k <= n; ++k) {
            const glm::vec2 p = a + (b - a) * (float(k) / float(n));
            in.mouse = at(p.x, p.y);
            step();
        }
        in.buttons[0] = false;
        step();
        in.ctrl = in.shift = in.alt = false;
        step();
    } else if (v == "drag-key") {  // drag-key ADDRESS INDEX SECONDS: drags a key in the timeline panel
        const std::string target = address(arg(c, 0)).str();
        const int ti = trackIndex(w.scene().timeline, target);
        if (ti < 0) throw Failure{1, "no track on " + arg(c, 0)};
        mS.timeline.allTracks = true;
        mS.timeline.curves = false;
        mS.ui.bottomTab = BottomTab::Timeline;
        step(2);
        const std::vector<size_t> shown = tracksOf(w.scene().timeline, {}, true);
        const size_t at = size_t(std::find(shown.begin(), shown.end(), size_t(ti)) - shown.begin());
        mApp.timeline().scrollTo(int(at));  // its row first
        step(2);
        const size_t row = at - size_t(mApp.timeline().scroll());
        const Key& key = w.scene().timeline.tracks[size_t(ti)].keys.at(size_t(num(c, 1)));
        const ImVec4 area = mApp.timeline().keyArea();
        if (!(area.z > 0)) throw Failure{1, "the timeline panel is not shown"};
        const TimeView view = resolvedView(mS.timeline.ruler, w.scene().timeline);  // the ruler may be zoomed
        const float span = view.t1 - view.t0;
        if (key.time < view.t0 || key.time > view.t1) throw Failure{1, "the key at " + std::to_string(key.time) + " s is out of the timeline's view"};
        const float px = area.x + (key.time - view.t0) / span * area.z;
        const float py = area.y + (float(row) + 0.5f) * ImGui::GetFrameHeight();
        dragFromTo(ImVec2(px, py), ImVec2(px + num(c, 2) / span * area.z, py), 0, 10);
    } else {
        return false;
    }
    return true;
}

}  // namespace scree::editor
