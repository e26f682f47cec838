#!/usr/bin/env python3
"""The editor's first hour (issue 20), driven as a new user drove it: real X input through
xdotool on an Xvfb display, the default level at 1600x900, what the window shows read back from
the editor's --probe file. Each test is one of the trial's findings and fails on the editor as
it was before the fix.

    first_hour.py EDITOR CONTENT_DIR OUT_DIR TEST...      (run under xvfb-run; TEST: a name below, or all)

Response times (from the X event to the first frame that shows the answer) are printed as
"response: WHAT MS"; tools/editor-response.sh collects them, with and without load.
"""
import json
import os
import shutil
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xeditor import Editor, Failure, xdo  # noqa: E402

EDITOR = CONTENT = OUT = None
RESPONSES = []


def level(name="level"):
    """A copy of the default level (its textures, mesh and presets linked): the tests may save it."""
    root = os.path.join(OUT, name)
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(os.path.join(root, "scenes"))
    for d in ("textures", "meshes", "presets"):
        os.symlink(os.path.join(CONTENT, d), os.path.join(root, d))
    path = os.path.join(root, "scenes", "default.json")
    shutil.copyfile(os.path.join(CONTENT, "scenes", "default.json"), path)
    return path


def check(cond, what, st=None):
    if not cond:
        raise Failure(what + ("" if st is None else "\n  state: " + json.dumps({k: st.get(k) for k in ("history", "document", "selection", "status", "focus", "dialog", "viewport")})[:1200]))


def response(what, seconds):
    RESPONSES.append((what, seconds))
    print("response: %s %.0f ms" % (what, seconds * 1000.0), flush=True)


def undo_steps(st):
    return st.get("history", {}).get("undo", [])


def messages(st):
    return st.get("messages", [])


def first_rock(ed, layer="layer_1", index=0):
    return ed.rock(layer, index)


def select_rock(ed, layer="layer_1", index=0):
    r = first_rock(ed, layer, index)
    t0 = ed.click(r["x"], r["y"])
    st, dt = ed.wait(lambda s: s["selection"] == [r["address"]] and s["viewport"]["outlines"] >= 1 and s["gizmo"]["drawn"], since=t0,
                     what="the rock %s selected, outlined, with its gizmo" % r["address"])
    return r, st, dt


def click_widget(ed, name, button=1, st=None):
    x, y = ed.centre(name, st)
    return ed.click(x, y, button)


def time_x(st, t):
    x, y, w, h = st["widgets"]["timeline.ruler"]["rect"]
    v0, v1 = st["timeline"]["view"]
    return x + (t - v0) / (v1 - v0) * w, y + h / 2


# 1 ---------------------------------------------------------------------------------------------
def test_gizmo_click_is_no_edit():
    """A click on a gizmo handle without a move, or a drag back to where it began, is no edit."""
    ed = Editor(EDITOR, level())
    try:
        r, st, dt = select_rock(ed)
        response("select a rock", dt)
        check(undo_steps(st) == [] and not st["document"]["dirty"], "selecting changed the document", st)
        for mode_key, handle in (("w", "ground"), ("e", "rx"), ("r", "s")):
            ed.key(mode_key)
            st, _ = ed.wait(lambda s: s["gizmo"]["drawn"] and handle in s["gizmo"].get("handles", {}), what="the %s handle" % handle)
            hx, hy = st["gizmo"]["handles"][handle]
            t0 = ed.click(hx, hy)
            time.sleep(0.6)
            st, _ = ed.wait(lambda s: not s["viewport"]["dragging"], since=t0, what="the click to end")
            check(undo_steps(st) == [], "a click on the %s handle made a step: %s" % (handle, undo_steps(st)), st)
            check(not st["document"]["dirty"], "a click on the %s handle made the document dirty" % handle, st)
            check(st["document"]["overrides"] == 0, "a click on the %s handle made an override record" % handle, st)
            check(not any("Edited" in m["text"] for m in messages(st)), "a click said something was edited", st)
        # A drag that goes away and comes back to where it was grabbed: no step either.
        ed.key("w")
        st, _ = ed.wait(lambda s: "ground" in s["gizmo"].get("handles", {}), what="the move gizmo")
        hx, hy = st["gizmo"]["handles"]["ground"]
        t0 = ed.drag(hx, hy, hx + 70, hy + 20, steps=8, release=False)
        st, dt = ed.wait(lambda s: len(undo_steps(s)) == 1 and s["viewport"]["dragging"], since=t0, what="the drag to move the rock")
        response("gizmo drag (first frame that moved the rock)", dt)
        for i in range(1, 9):
            time.sleep(0.02)
            ed.move(hx + 70 - 70 * i / 8, hy + 20 - 20 * i / 8)
        time.sleep(0.3)
        xdo("mouseup", 1)
        st, _ = ed.wait(lambda s: not s["viewport"]["dragging"], what="the drag to end")
        time.sleep(0.3)
        st = ed.state()
        check(undo_steps(st) == [], "a drag back to where it began left a step: %s" % undo_steps(st), st)
        check(not st["document"]["dirty"] and st["document"]["overrides"] == 0, "a drag back to where it began left the document changed", st)
        # A real move is one step.
        t0 = ed.drag(hx, hy, hx + 60, hy, steps=6)
        st, _ = ed.wait(lambda s: len(undo_steps(s)) == 1 and not s["viewport"]["dragging"], since=t0, what="a real move")
        check(st["document"]["dirty"], "a move did not make the document dirty", st)
    finally:
        ed.close()


# 2 ---------------------------------------------------------------------------------------------
def test_inspector_and_key_button_at_the_playhead():
    """An animated property shows the curve's value at the playhead; keying it keeps the curve."""
    path = level()
    ed = Editor(EDITOR, path)
    try:
        st = ed.state()
        click_widget(ed, "outliner.layers/2", st=st)
        st, _ = ed.wait(lambda s: s["selection"] == ["layers/2"] and "inspector.Deposit.coverage" in s["widgets"], what="layer scree in the inspector")
        ed.key("ctrl+s")  # the playhead is saved with the level: a file to compare with
        x, y = time_x(st, 1.5)
        t0 = ed.click(x, y)
        st, _ = ed.wait(lambda s: abs(s["document"]["time"] - 1.5) < 0.03, since=t0, what="the playhead at 1.5 s")
        want = 0.15 + (0.5 - 0.15) * st["document"]["time"] / 3.0  # the track: 0.15 at 0 s, 0.5 at 3 s, linear
        # The inspector draws before the timeline moves the playhead: the frame after shows it.
        try:
            st, _ = ed.wait(lambda s: abs(float(s["widgets"]["inspector.Deposit.coverage"]["text"]) - want) < 1e-3, timeout=3, what="the curve's value")
        except Failure:
            st = ed.state()
            check(False, "the inspector shows coverage %s at %.3f s; the curve gives %.4f" % (st["widgets"]["inspector.Deposit.coverage"]["text"], st["document"]["time"], want), st)
        check("inspector.Deposit.coverage.spread" in st["widgets"], "a spread track does not say its rocks play it with offsets", st)
        t0 = click_widget(ed, "inspector.key.layers/2/deposit/coverage", st=st)
        st, _ = ed.wait(lambda s: len(undo_steps(s)) == 1, since=t0, what="the key button's step")
        ed.key("ctrl+s")
        st, _ = ed.wait(lambda s: not s["document"]["dirty"], what="the save")
        track = next(t for t in json.load(open(path))["timeline"]["tracks"] if t["target"] == "layers/2/deposit/coverage")
        keys = [(k["t"], k["value"]) for k in track["keys"]]
        check(len(keys) == 3, "the key button did not add one key: %s" % keys)
        for t in (0.4, 0.75, 1.2, 1.9, 2.6):
            a = max(k for k in keys if k[0] <= t)
            b = min(k for k in keys if k[0] > t)
            v = a[1] + (b[1] - a[1]) * (t - a[0]) / (b[0] - a[0])
            check(abs(v - (0.15 + 0.35 * t / 3.0)) < 1e-3, "the curve changed shape at %.2f s: %.4f, was %.4f" % (t, v, 0.15 + 0.35 * t / 3.0))
    finally:
        ed.close()


# 3 ---------------------------------------------------------------------------------------------
def text_field(ed, name):
    """A number field turned into text (Ctrl+click), as a user types a value."""
    st = ed.state()
    x, y = ed.centre(name, st)
    ed.click(x, y, mods=("ctrl",))
    return ed.wait(lambda s: s["focus"]["want_text"], what="the field %s to take text" % name)[0]


def test_keys_in_text_fields_survive_slow_frames():
    """Enter, Ctrl+A and what follows them reach the right field with 400 ms frames."""
    path = level()
    ed = Editor(EDITOR, path, env={"SCREE_TEST_SLOW_FRAMES_MS": "400"})
    try:
        click_widget(ed, "outliner.layers/2")
        ed.wait(lambda s: "inspector.Layer rules.spacing" in s["widgets"], what="the layer's rules")
        text_field(ed, "inspector.Layer rules.spacing")
        ed.key("ctrl+a")
        ed.type("0.9")
        t0 = ed.key("Return", "space")  # a quick Enter, then Space: play
        st, _ = ed.wait(lambda s: not s["focus"]["want_text"] and s["timeline"]["playing"], since=t0, timeout=15,
                        what="Enter to close the field and Space to start playback")
        check(st["widgets"]["inspector.Layer rules.spacing"]["text"] == "0.9", "the typed spacing is %s, not 0.9" % st["widgets"]["inspector.Layer rules.spacing"]["text"], st)
        ed.key("space")
        ed.wait(lambda s: not s["timeline"]["playing"], what="Space to pause")
        # Save As: Ctrl+A in the name field replaces the name; what is typed is where it goes.
        target = os.path.join(OUT, "typed", "saved.json")
        os.makedirs(os.path.dirname(target), exist_ok=True)
        ed.key("ctrl+shift+s")
        st, _ = ed.wait(lambda s: "dialog.name" in s["widgets"], what="the Save As dialog")
        click_widget(ed, "dialog.name", st=st)
        ed.wait(lambda s: s["focus"]["want_text"], what="the name field")
        ed.key("ctrl+a")
        ed.type(target)
        st, _ = ed.wait(lambda s: s["widgets"].get("dialog.name", {}).get("text") == target, timeout=20, what="the typed name")
        click_widget(ed, "dialog.ok", st=st)
        ed.wait(lambda s: s["document"]["path"] == target and not s["document"]["dirty"], what="the level saved at the typed path")
        check(os.path.exists(target), "nothing at " + target)
    finally:
        ed.close()


# 4 ---------------------------------------------------------------------------------------------
def test_open_uses_the_typed_path():
    path = level()
    other = level("other")
    ed = Editor(EDITOR, path)
    try:
        ed.key("ctrl+o")
        st, _ = ed.wait(lambda s: "dialog.path" in s["widgets"], what="the Open dialog")
        click_widget(ed, "dialog.path", st=st)
        ed.wait(lambda s: s["focus"]["want_text"], what="the path field")
        ed.key("ctrl+a")
        missing = os.path.join(OUT, "nowhere", "missing.json")
        ed.type(missing)
        st, _ = ed.wait(lambda s: s["widgets"]["dialog.path"]["text"] == missing, what="the typed path %s (the field: the last state's widgets)" % missing)
        click_widget(ed, "dialog.ok", st=st)
        st, _ = ed.wait(lambda s: "dialog.error" in s["widgets"], what="the dialog to say the file is missing")
        check("not found" in st["widgets"]["dialog.error"]["text"] and missing in st["widgets"]["dialog.error"]["text"],
              "the dialog says %r" % st["widgets"]["dialog.error"]["text"], st)
        check(st["document"]["path"] == path and st["dialog"]["open"], "the document or the dialog changed on a missing file", st)
        click_widget(ed, "dialog.path", st=st)
        ed.key("ctrl+a")
        ed.type(other)
        st, _ = ed.wait(lambda s: s["widgets"]["dialog.path"]["text"] == other, what="the other path")
        click_widget(ed, "dialog.ok", st=st)
        ed.wait(lambda s: s["document"]["path"] == other, timeout=60, what="the typed file opened")
    finally:
        ed.close()


# 5 ---------------------------------------------------------------------------------------------
def panel(st, name):
    return st["panels"][name]


def test_resizing_keeps_the_layout_and_redraws():
    ed = Editor(EDITOR, level())
    try:
        st0 = ed.settle()
        left0, right0, bottom0 = panel(st0, "outliner")[2], panel(st0, "inspector")[2], panel(st0, "history")[3]
        ed.resize(200, 120)
        ed.wait(lambda s: s["window"][0] <= 220, what="the small window")
        time.sleep(0.5)
        ed.resize(1600, 900)
        st, _ = ed.wait(lambda s: s["window"][0] == 1600 and s["viewport"]["refined"] and s["viewport"]["picture"] == [round(s["viewport"]["rect"][2]), round(s["viewport"]["rect"][3])],
                        timeout=20, what="the full window with a picture of the viewport's size")
        check(abs(panel(st, "outliner")[2] - left0) < 1 and abs(panel(st, "inspector")[2] - right0) < 1 and abs(panel(st, "history")[3] - bottom0) < 1,
              "the panels did not come back: %s %s %s, were %s %s %s" % (panel(st, "outliner")[2], panel(st, "inspector")[2], panel(st, "history")[3], left0, right0, bottom0), st)
        # The bottom splitter: visible, a resize cursor, a near miss still grabs it, and the view redraws at its new size.
        bx, by, bw, bh = st["widgets"]["split.bottom"]["rect"]
        ed.move(bx + bw / 3, by + bh / 2)
        st, _ = ed.wait(lambda s: s["cursor"] == 3, what="the resize cursor over the splitter")  # ImGuiMouseCursor_ResizeNS
        near = by + 1  # the splitter's edge, a pixel into what used to be the viewport
        t0 = ed.drag(bx + bw / 3, near, bx + bw / 3, near - 90, steps=6)
        st, _ = ed.wait(lambda s: abs(panel(s, "history")[3] - (bottom0 + 90)) < 3 and s["viewport"]["refined"] and
                        s["viewport"]["picture"] == [round(s["viewport"]["rect"][2]), round(s["viewport"]["rect"][3])], since=t0, timeout=20,
                        what="the bottom panel 90 px taller and the view redrawn at its size")
        check(st["selection"] == [] and not st["viewport"]["boxing"], "the splitter drag started a box selection", st)
        # View > Reset layout.
        click_widget(ed, "menubar.View")
        st, _ = ed.wait(lambda s: "menu.view.reset_layout" in s["widgets"], what="the View menu")
        click_widget(ed, "menu.view.reset_layout", st=st)
        st, _ = ed.wait(lambda s: abs(panel(s, "history")[3] - bottom0) < 1, what="the layout reset")
    finally:
        ed.close()


# 6 ---------------------------------------------------------------------------------------------
def test_status_and_messages():
    ed = Editor(EDITOR, level(), size=(1100, 800), prefs={"autosave_seconds": 1})
    try:
        st = ed.settle()
        check("saved" != st["widgets"]["status.left"]["text"], "the status says 'saved' right after opening", st)
        # A refusal said in the status: its text stops before the figures on the right.
        ed.key("ctrl+d")
        st, _ = ed.wait(lambda s: "select one or more rocks" in s["widgets"]["status.left"]["text"], what="the refusal in the status")
        lx, ly, lw, lh = st["widgets"]["status.left"]["rect"]
        rx = st["widgets"]["status.right"]["rect"][0]
        check(lx + lw <= rx, "the status text (to %.0f) runs into the figures (from %.0f)" % (lx + lw, rx), st)
        # The same refusal three times: one line, counted.
        for _ in range(2):
            ed.key("ctrl+d")
            time.sleep(0.2)
        click_widget(ed, "outliner.layers/2")
        ed.wait(lambda s: "inspector.Layer rules.spacing" in s["widgets"], what="the layer's rules")
        for _ in range(3):
            text_field(ed, "inspector.Layer rules.spacing")
            ed.key("ctrl+a")
            ed.type("0")
            ed.key("Return")
            time.sleep(0.3)
        click_widget(ed, "tab.Messages")
        st, _ = ed.wait(lambda s: s["tab"]["bottom"] == "messages" and any("spacing" in m["text"] for m in messages(s)), what="the messages")
        refusals = [m for m in messages(st) if "spacing" in m["text"]]
        check(len(refusals) == 1 and refusals[0]["count"] == 3, "three refusals are %s" % refusals, st)
        # Long lines wrap inside the panel.
        panel_rect = st["widgets"]["messages.panel"]["rect"]
        for k, v in st["widgets"].items():
            if k.startswith("messages.") and k != "messages.panel":
                check(v["rect"][0] + v["rect"][2] <= panel_rect[0] + panel_rect[2] + 1, "message %s runs past the panel" % k, st)
        # Autosave (every second here): a clean document is not written; an edit is written once,
        # and not again while nothing else changes.
        time.sleep(2.2)
        check(not any(m["text"].startswith("Autosaved") for m in messages(ed.state())), "autosaved a clean document", ed.state())
        text_field(ed, "inspector.Layer rules.spacing")
        ed.key("ctrl+a")
        ed.type("1.3")
        ed.key("Return")
        ed.wait(lambda s: s["document"]["dirty"], what="an edit")
        time.sleep(3.5)
        st = ed.state()
        saves = [m for m in messages(st) if m["text"].startswith("Autosaved")]
        check(len(saves) == 1 and saves[0]["count"] == 1, "one edit autosaved %s" % saves, st)
    finally:
        ed.close()


# 7 ---------------------------------------------------------------------------------------------
def test_saving_rewrites_no_number():
    path = level()
    original = open(path).read()
    ed = Editor(EDITOR, path)
    try:
        click_widget(ed, "outliner.sun")
        st, _ = ed.wait(lambda s: "inspector.Sun.intensity" in s["widgets"], what="the sun in the inspector")
        text_field(ed, "inspector.Sun.intensity")
        ed.key("ctrl+a")
        ed.type("2.75")
        ed.key("Return")
        ed.wait(lambda s: len(undo_steps(s)) == 1, what="the edit")
        ed.key("ctrl+s")
        ed.wait(lambda s: not s["document"]["dirty"], what="the save")
        saved = open(path).read()
        a, b = original.splitlines(), saved.splitlines()
        changed = [(x, y) for x, y in zip(a, b) if x != y]
        check(len(a) == len(b) and len(changed) == 1 and "2.75" in changed[0][1], "one edit changed %d lines: %s" % (len(changed), changed[:4]))
    finally:
        ed.close()


# 8 ---------------------------------------------------------------------------------------------
def test_every_input_answers_at_once():
    """The frame that shows the answer to a click, an undo, a drag does not wait for a full render."""
    ed = Editor(EDITOR, level())
    try:
        r, st, dt = select_rock(ed, "layer_3")
        check(st["viewport"]["rendered"] != "full", "the selection waited for a full render", st)
        response("select", dt)
        hx, hy = st["gizmo"]["handles"]["ground"]
        t0 = ed.drag(hx, hy, hx + 50, hy, steps=5)
        st, _ = ed.wait(lambda s: len(undo_steps(s)) == 1 and not s["viewport"]["dragging"], since=t0, what="the move")
        ed.settle()
        t0 = ed.key("ctrl+z")
        st, dt = ed.wait(lambda s: len(undo_steps(s)) == 0, since=t0, what="the undo")
        check(st["viewport"]["rendered"] != "full", "the undo waited for a full render", st)
        response("undo", dt)
        # A rule dragged: quick pictures while it moves.
        click_widget(ed, "outliner.layers/3")
        st, _ = ed.wait(lambda s: "inspector.Layer rules.slope" in s["widgets"], what="the layer's rules")
        x, y, w, h = st["widgets"]["inspector.Layer rules.slope"]["rect"]
        before = st["widgets"]["inspector.Layer rules.slope"]["text"]
        t0 = ed.drag(x + w * 0.75, y + h / 2, x + w * 0.75 - 40, y + h / 2, steps=8, release=False)
        # The answer: the slider's new value with the busy sign, then the rocks placed again.
        st, dt = ed.wait(lambda s: s["widgets"]["inspector.Layer rules.slope"]["text"] != before and s["viewport"]["busy_shown"], since=t0, timeout=20,
                         what="the rule drag's new value and the busy sign")
        response("rule drag: the value and the busy sign", dt)
        st, dt = ed.wait(lambda s: len(undo_steps(s)) == 1, since=t0, timeout=20, what="the rule drag's first step")
        response("rule drag: the rocks placed again", dt)
        xdo("mouseup", 1)
        ed.settle()
        # A terrain rebuild: the busy sign while it runs.
        click_widget(ed, "outliner.terrain")
        st, _ = ed.wait(lambda s: "inspector.Erosion.droplets" in s["widgets"], what="the terrain's erosion")
        text_field(ed, "inspector.Erosion.droplets")
        ed.key("ctrl+a")
        ed.type("150000")
        t0 = ed.key("Return")
        st, dt = ed.wait(lambda s: s["viewport"]["busy_shown"], since=t0, timeout=20, what="the busy sign of the terrain rebuild")
        response("terrain rebuild: busy sign", dt)
    finally:
        ed.close()


# 9 ---------------------------------------------------------------------------------------------
def test_names_a_designer_reads():
    ed = Editor(EDITOR, level())
    try:
        click_widget(ed, "outliner.layers/2")
        st, _ = ed.wait(lambda s: "inspector.label.specular_deposit_strength" in s["widgets"], what="the layer's deposit")
        labels = {k: v["text"] for k, v in st["widgets"].items() if k.startswith("inspector.label.")}
        check(labels["inspector.label.specular_deposit_strength"] == "Specular deposit strength", "the label is %r" % labels["inspector.label.specular_deposit_strength"], st)
        check(not any("_" in t for t in labels.values()), "snake_case labels: %s" % [t for t in labels.values() if "_" in t], st)
        insp = panel(st, "inspector")
        for k, v in st["widgets"].items():
            if k.startswith("inspector.label."):
                check(v["rect"][0] + v["rect"][2] <= insp[0] + insp[2], "the label %s runs out of the inspector" % k, st)
        check(st["widgets"]["inspector.Layer rules.count"]["text"] == "from density", "count shows %r" % st["widgets"]["inspector.Layer rules.count"]["text"], st)
        # The scene deposit's line is off at the end of the default timeline (the playhead's 8 s).
        click_widget(ed, "outliner.deposit")
        st, _ = ed.wait(lambda s: "inspector.Scene deposit.line" in s["widgets"], what="the scene deposit")
        check(st["widgets"]["inspector.Scene deposit.line"]["text"] == "off", "the deposit line shows %r" % st["widgets"]["inspector.Scene deposit.line"]["text"], st)
        # A preset's preview stays in view while its lower parameters are edited.
        click_widget(ed, "tab.Presets")
        st, _ = ed.wait(lambda s: any(k.startswith("preset.thumb.") for k in s["widgets"]), what="the presets' thumbnails")
        xs = sorted(k for k in st["widgets"] if k.startswith("preset.thumb."))
        click_widget(ed, xs[0], st=st)
        st, _ = ed.wait(lambda s: "preset.preview" in s["widgets"], timeout=20, what="the preset's preview")
        insp = panel(st, "inspector")
        ed.move(insp[0] + insp[2] / 2, insp[1] + insp[3] * 0.8)
        for _ in range(12):
            xdo("click", 5)
            time.sleep(0.05)
        st, _ = ed.wait(lambda s: s["inspector"]["scroll"] > 0, what="the parameters scrolled")
        px, py, pw, ph = st["widgets"]["preset.preview"]["rect"]
        check(py >= insp[1] and py + ph <= insp[1] + insp[3], "the preview left the view when the parameters scrolled", st)
    finally:
        ed.close()


# 10 --------------------------------------------------------------------------------------------
def test_small_ones():
    path = level()
    ed = Editor(EDITOR, path)
    try:
        st = ed.settle()
        # Home: no keyboard focus, no tooltip on the toolbar's first button.
        click_widget(ed, "button.gizmo.move", st=st)
        ed.move(panel(st, "viewport")[0] + 400, panel(st, "viewport")[1] + 300)
        time.sleep(0.3)
        ed.key("Home")
        time.sleep(1.0)
        st = ed.state()
        check(not st["focus"]["nav_visible"] and not st["focus"]["tooltip"], "Home left keyboard focus or a tooltip: %s" % st["focus"], st)
        home_eye = st["camera"]["eye"]
        # F with nothing selected frames as Home does (from another view: the wheel dollies in).
        vx, vy = panel(st, "viewport")[0] + 400, panel(st, "viewport")[1] + 300
        ed.move(vx, vy)
        for _ in range(3):
            xdo("click", 4)
            time.sleep(0.05)
        st, _ = ed.wait(lambda s: max(abs(a - b) for a, b in zip(s["camera"]["eye"], home_eye)) > 0.5, what="the wheel to move the camera")
        ed.key("Escape")
        ed.key("f")
        time.sleep(0.5)
        st = ed.state()
        check(max(abs(a - b) for a, b in zip(st["camera"]["eye"], home_eye)) < 1e-3, "F framed %s, Home %s" % (st["camera"]["eye"], home_eye), st)
        # A double click 80 ms apart renames a layer.
        x, y = ed.centre("outliner.layers/2")
        ed.double_click(x, y, gap_ms=80)
        ed.wait(lambda s: "outliner.rename.layers/2" in s["widgets"], what="the rename field after a double click 80 ms apart")
        ed.key("Escape")
        # File > Autosave now is a command in the menu.
        click_widget(ed, "menubar.File")
        st, _ = ed.wait(lambda s: "menu.file.autosave_now" in s["widgets"], what="File > Autosave now")
        ed.key("Escape")
        # Save As can make a folder.
        ed.key("ctrl+shift+s")
        st, _ = ed.wait(lambda s: "dialog.new_folder" in s["widgets"], what="Save As with New folder")
        click_widget(ed, "dialog.new_folder", st=st)
        st, _ = ed.wait(lambda s: "dialog.folder_name" in s["widgets"] and s["focus"]["want_text"], what="the folder's name field")
        ed.type("made-here")
        click_widget(ed, "dialog.create")
        made = os.path.join(os.path.dirname(path), "made-here")
        st, _ = ed.wait(lambda s: s["widgets"].get("dialog.path", {}).get("text") == made, what="the new folder, entered")
        check(os.path.isdir(made), "no folder " + made)
        ed.key("Escape")
        # Moving a boulder makes room for stones (or takes it): said in the status.
        ed.wait(lambda s: not s["dialog"]["open"], what="the dialog closed")
        r, st, _ = select_rock(ed, "layer_1")
        hx, hy = st["gizmo"]["handles"]["ground"]
        ed.drag(hx, hy, hx + 120, hy + 40, steps=10)
        st, _ = ed.wait(lambda s: len(undo_steps(s)) == 1 and not s["viewport"]["dragging"], what="the boulder moved")
        st, _ = ed.wait(lambda s: "placed where it was" in s["widgets"]["status.left"]["text"] or "removed" in s["widgets"]["status.left"]["text"],
                        what="the status to say what happened to the stones")
    finally:
        ed.close()


# 11 --------------------------------------------------------------------------------------------
def drag_slider(ed, name, dx):
    st = ed.state()
    x, y, w, h = st["widgets"][name]["rect"]
    x0 = x + w / 2
    ed.drag(x0, y + h / 2, x0 + dx, y + h / 2, steps=8)
    time.sleep(0.3)


def test_undo_cannot_be_fooled():
    ed = Editor(EDITOR, level())
    try:
        click_widget(ed, "outliner.layers/2")
        st, _ = ed.wait(lambda s: "inspector.Deposit.thickness" in s["widgets"], what="the layer's deposit")
        # Not animated: the layer's thickness and transition (coverage has a track).
        t0v, r0v = st["widgets"]["inspector.Deposit.thickness"]["text"], st["widgets"]["inspector.Deposit.transition"]["text"]
        drag_slider(ed, "inspector.Deposit.thickness", 60)
        drag_slider(ed, "inspector.Deposit.transition", 60)
        st, _ = ed.wait(lambda s: len(undo_steps(s)) == 2, what="two drags, two steps")
        t1v, r1v = st["widgets"]["inspector.Deposit.thickness"]["text"], st["widgets"]["inspector.Deposit.transition"]["text"]
        check(t1v != t0v and r1v != r0v, "the drags changed nothing", st)
        ed.key("ctrl+z")
        st, _ = ed.wait(lambda s: len(undo_steps(s)) == 1, what="the first undo")
        check(st["widgets"]["inspector.Deposit.transition"]["text"] == r0v and st["widgets"]["inspector.Deposit.thickness"]["text"] == t1v,
              "the first undo gave thickness %s transition %s" % (st["widgets"]["inspector.Deposit.thickness"]["text"], st["widgets"]["inspector.Deposit.transition"]["text"]), st)
        ed.key("ctrl+z")
        st, _ = ed.wait(lambda s: len(undo_steps(s)) == 0, what="the second undo")
        check(st["widgets"]["inspector.Deposit.thickness"]["text"] == t0v, "the second undo gave thickness %s" % st["widgets"]["inspector.Deposit.thickness"]["text"], st)
        # A value typed is one step however many keys it took; the value it has, typed again, no step.
        for typed, steps in (("0.7", 1), ("0.7", 1)):
            text_field(ed, "inspector.Deposit.thickness")
            ed.key("ctrl+a")
            ed.type(typed)
            ed.key("Return")
            st, _ = ed.wait(lambda s: not s["focus"]["want_text"], what="the field closed")
            time.sleep(0.6)
            st = ed.state()
            check(st["widgets"]["inspector.Deposit.thickness"]["text"] == typed, "typed %s, the field shows %s" % (typed, st["widgets"]["inspector.Deposit.thickness"]["text"]), st)
            check(undo_steps(st) == ["Set Deposit thickness"] * steps, "typing %s left the steps %s" % (typed, undo_steps(st)), st)
    finally:
        ed.close()


# Bring your own rock (issue 21) -------------------------------------------------------------
def test_import_a_mesh_by_hand():
    """The Assets tab: Import mesh..., the path typed in the file browser, the bake on its worker
    (the window keeps drawing: frames go on while it runs), the new asset's thumbnail and its
    problems; given to the current layer with its button; undone with Ctrl+Z."""
    path = level()
    mesh = os.path.join(OUT, "user_rock.obj")
    with open(mesh, "w") as f:  # a box with one corner pushed in: a concave crease to gather snow
        f.write("v -1 -0.6 1\nv 1 -0.6 1\nv 1 0.6 1\nv -1 0.6 1\nv -1 -0.6 -1\nv 1 -0.6 -1\nv 0.4 0.1 -0.5\nv -1 0.6 -1\n"
                "f 1 2 3 4\nf 6 5 8 7\nf 5 1 4 8\nf 2 6 7 3\nf 4 3 7 8\nf 5 6 2 1\n")
    ed = Editor(EDITOR, path)
    try:
        click_widget(ed, "tab.Assets")
        st, _ = ed.wait(lambda s: "button.asset.import" in s["widgets"], what="the Assets tab")
        check(st["document"]["assets"] == ["boulder", "slab"], "the level's assets: %s" % st["document"]["assets"], st)
        click_widget(ed, "button.asset.import", st=st)
        st, _ = ed.wait(lambda s: "dialog.path" in s["widgets"], what="the file browser")
        click_widget(ed, "dialog.path", st=st)
        ed.wait(lambda s: s["focus"]["want_text"], what="the path field")
        ed.key("ctrl+a")
        ed.type(mesh)
        st, _ = ed.wait(lambda s: s["widgets"]["dialog.path"]["text"] == mesh, what="the typed path")
        t0 = click_widget(ed, "dialog.ok", st=st)
        frames = []
        st, dt = ed.wait(lambda s: frames.append(s["frame"]) or "asset.thumb.user_rock" in s["widgets"], since=t0, timeout=120,
                         what="the imported asset's thumbnail")
        print("response: import and bake %.0f" % (dt * 1000), flush=True)
        check(st["document"]["assets"] == ["boulder", "slab", "user_rock"], "the assets after the import: %s" % st["document"]["assets"], st)
        check(st["history"]["undo"][-1] == "Import user_rock", "the history's last step: %s" % st["history"]["undo"][-1:], st)
        check(len(set(frames)) > 3, "the window kept drawing while the bake ran (%d frames)" % len(set(frames)), st)
        check(os.path.exists(os.path.join(os.path.dirname(path), "baked", "user_rock_cavity.png")), "the cavity was baked beside the level", st)
        ed.shot(os.path.join(OUT, "assets_tab.png"))
        layer = st["widgets"]["asset.to_layer.user_rock"]["text"]
        t1 = click_widget(ed, "asset.to_layer.user_rock")
        st, _ = ed.wait(lambda s: s["history"]["undo"][-1].startswith("Assign user_rock"), since=t1, what="the asset given (%s)" % layer)
        ed.settle()
        ed.shot(os.path.join(OUT, "assigned.png"))
        ed.key("ctrl+z")
        st, _ = ed.wait(lambda s: s["history"]["undo"][-1] == "Import user_rock", what="the assignment undone")
    finally:
        ed.close()


def test_export_by_hand():
    """File > Export...: the menu item, the file browser at <level>.glb beside the level, OK; the
    status says what was written, and the file is a glTF with every rock (our own check of it)."""
    path = level()
    ed = Editor(EDITOR, path)
    try:
        click_widget(ed, "menubar.File")
        st, _ = ed.wait(lambda s: "menu.file.export" in s["widgets"], what="File > Export...")
        click_widget(ed, "menu.file.export", st=st)
        want = os.path.join(os.path.dirname(path), "default.glb")
        field = lambda s, k: s["widgets"].get(k, {}).get("text")  # noqa: E731
        st, _ = ed.wait(lambda s: field(s, "dialog.path") == os.path.dirname(want) and field(s, "dialog.name") == "default.glb",
                        what="the file browser at " + want)
        t0 = click_widget(ed, "dialog.ok", st=st)
        st, dt = ed.wait(lambda s: s["status"]["text"].startswith("Exported default.glb"), since=t0, timeout=30, what="the export's status line")
        print("response: export %.0f" % (dt * 1000), flush=True)
        check(os.path.getsize(want) > 1000000, "the glb's size: %d" % os.path.getsize(want), st)
        check(" rocks in " in st["status"]["text"], "the status line: %s" % st["status"]["text"], st)
        ed.shot(os.path.join(OUT, "exported.png"))
    finally:
        ed.close()
    with open(want, "rb") as f:
        head = f.read(4)
    check(head == b"glTF", "the file's magic: %r" % head)


TESTS = {name[5:]: f for name, f in sorted(globals().items()) if name.startswith("test_")}


def main():
    global EDITOR, CONTENT, OUT
    if len(sys.argv) < 5:
        print(__doc__, file=sys.stderr)
        return 2
    EDITOR, CONTENT, OUT = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
    os.makedirs(OUT, exist_ok=True)
    names = list(TESTS) if sys.argv[4:] == ["all"] else sys.argv[4:]
    failed = []
    for n in names:
        if n not in TESTS:
            print("unknown test %s (tests: %s)" % (n, ", ".join(TESTS)), file=sys.stderr)
            return 2
        start = time.monotonic()
        try:
            TESTS[n]()
            print("ok   %s (%.1f s)" % (n, time.monotonic() - start), flush=True)
        except Failure as e:
            print("FAIL %s (%.1f s): %s" % (n, time.monotonic() - start, e), flush=True)
            failed.append(n)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
