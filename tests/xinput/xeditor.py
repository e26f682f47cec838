"""Drives scree-editor with real X input, as a hand would: xdotool moves the pointer, clicks,
presses and types on an X display (Xvfb in the tests), so every event goes through the X server,
GLFW and Dear ImGui. What the editor shows comes back from its --probe file (editor/app/Probe.h):
one JSON object per frame shown, stamped with the frame's time on the monotonic clock.

    ed = Editor(editor_binary, scene)          # starts it, waits for the first picture
    rock = ed.rock("layer_2")                  # the nearest rock of a layer, where it is on screen
    t0 = ed.click(rock["x"], rock["y"])
    st, dt = ed.wait(lambda s: s["selection"] == [rock["address"]], since=t0)
    ed.close()
"""
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time


class Failure(Exception):
    pass


def xdo(*args):
    r = subprocess.run(["xdotool", *[str(a) for a in args]], capture_output=True, text=True)
    if r.returncode != 0:
        raise Failure("xdotool %s: %s" % (" ".join(str(a) for a in args), r.stderr.strip()))
    return r.stdout.strip()


class Editor:
    def __init__(self, binary, scene=None, size=(1600, 900), prefs=None, args=(), env=None, keep=None):
        self.tmp = tempfile.mkdtemp(prefix="scree-xinput-")
        self.probe = os.path.join(self.tmp, "state.json")
        config = os.path.join(self.tmp, "config", "scree")
        os.makedirs(config)
        if prefs is not None:
            with open(os.path.join(config, "editor.json"), "w") as f:
                json.dump(prefs, f)
        e = dict(os.environ, XDG_CONFIG_HOME=os.path.join(self.tmp, "config"), XDG_STATE_HOME=os.path.join(self.tmp, "state"))
        e.update(env or {})
        cmd = [binary] + ([scene] if scene else []) + ["--size", "%dx%d" % size, "--probe", self.probe] + list(args)
        self.log = open(os.path.join(self.tmp, "editor.log"), "w")
        self.proc = subprocess.Popen(cmd, env=e, stdout=self.log, stderr=subprocess.STDOUT)
        self.keep = keep
        self.size = size
        self.wait(lambda s: s.get("document", {}).get("path"), timeout=120, what="the editor to open its scene")
        self.window = xdo("search", "--sync", "--onlyvisible", "--name", "Scree Editor").split()[0]
        xdo("windowfocus", "--sync", self.window)
        self.settle()

    # What the editor shows ---------------------------------------------------------------
    def state(self):
        for _ in range(50):
            try:
                with open(self.probe) as f:
                    return json.load(f)
            except (OSError, ValueError):
                time.sleep(0.01)
        raise Failure("no probe file at " + self.probe)

    def wait(self, pred, timeout=10.0, since=None, what="the condition"):
        """Polls the probe until pred(state) holds in a frame shown after `since` (a monotonic
        time); returns the state and the seconds from `since` to that frame."""
        end = time.monotonic() + timeout
        last = None
        while time.monotonic() < end:
            if self.proc.poll() is not None:
                raise Failure("the editor exited (%s) waiting for %s; its log:\n%s" % (self.proc.returncode, what, self.log_text()))
            try:
                st = self.state()
            except Failure:
                time.sleep(0.01)
                continue
            last = st
            if (since is None or st["time"] >= since) and pred(st):
                return st, (st["time"] - since) if since is not None else 0.0
            time.sleep(0.005)
        raise Failure("timed out after %.1f s waiting for %s; last state: %s" % (timeout, what, summary(last)))

    def settle(self, timeout=60.0):
        """Until the refined picture is shown, nothing rebuilds and no input waits."""
        t = time.monotonic()
        return self.wait(lambda s: s["viewport"].get("refined") and not s["document"].get("busy") and s["time"] > t + 0.15,
                         timeout=timeout, what="the picture to settle")[0]

    def rock(self, group, index=0):
        st = self.state()
        rocks = st.get("rocks", {}).get(group, [])
        if len(rocks) <= index:
            raise Failure("fewer than %d rocks of %s in view" % (index + 1, group))
        return rocks[index]

    def widget(self, name, st=None):
        st = st or self.state()
        w = st.get("widgets", {}).get(name)
        if not w:
            raise Failure("no widget %s on screen (widgets: %s)" % (name, ", ".join(sorted(st.get("widgets", {})))))
        return w

    def settled_widget(self, name, timeout=10.0):
        """The widget once it stays where it is: the same place in two frames in a row (an idle
        editor still draws one every 50 ms). A popup's first frame is laid out before its size is
        known: it is not where a hand would click."""
        end = time.monotonic() + timeout
        last = None  # (frame, rect, since)
        while time.monotonic() < end:
            st = self.state()
            w = st.get("widgets", {}).get(name)
            now = time.monotonic()
            if w:
                if last and last[1] == w["rect"] and last[0] != st["frame"]:
                    return w
                if not last or last[1] != w["rect"]:
                    last = (st["frame"], w["rect"], now)
            time.sleep(0.01)
        return self.widget(name)

    def centre(self, name, st=None):
        x, y, w, h = self.settled_widget(name)["rect"]
        return x + w / 2, y + h / 2

    # Input ----------------------------------------------------------------------------------
    def move(self, x, y):
        xdo("mousemove", "--window", self.window, int(round(x)), int(round(y)))

    def click(self, x, y, button=1, mods=()):
        self.move(x, y)
        time.sleep(0.03)
        t = time.monotonic()
        for m in mods:
            xdo("keydown", m)
        xdo("click", button)
        for m in reversed(mods):
            xdo("keyup", m)
        return t

    def double_click(self, x, y, gap_ms=80):
        self.move(x, y)
        time.sleep(0.03)
        t = time.monotonic()
        xdo("click", "--repeat", 2, "--delay", gap_ms, 1)
        return t

    def drag(self, x0, y0, x1, y1, steps=12, button=1, step_s=0.02, release=True):
        self.move(x0, y0)
        time.sleep(0.05)
        t = time.monotonic()
        xdo("mousedown", button)
        for i in range(1, steps + 1):
            time.sleep(step_s)
            self.move(x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps)
        if release:
            time.sleep(0.05)
            xdo("mouseup", button)
        return t

    def key(self, *chords, delay_ms=None):
        t = time.monotonic()
        args = ["key"] + (["--delay", delay_ms] if delay_ms is not None else []) + list(chords)
        xdo(*args)
        return t

    def type(self, text, delay_ms=12):
        t = time.monotonic()
        xdo("type", "--delay", delay_ms, text)
        return t

    def resize(self, w, h):
        t = time.monotonic()
        xdo("windowsize", "--sync", self.window, w, h)
        return t

    def shot(self, path):
        """A screenshot of the X display as it is (ffmpeg's x11grab), to look at."""
        w, h = self.size
        r = subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-f", "x11grab", "-video_size", "%dx%d" % (w, h),
                            "-i", os.environ.get("DISPLAY", ":0"), "-frames:v", "1", path], capture_output=True, text=True)
        if r.returncode != 0:
            raise Failure("ffmpeg x11grab: " + r.stderr.strip())
        return path

    # Ending -----------------------------------------------------------------------------------
    def log_text(self):
        self.log.flush()
        with open(os.path.join(self.tmp, "editor.log")) as f:
            return f.read()[-4000:]

    def close(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGKILL)
            self.proc.wait()
        self.log.close()
        if self.keep:
            shutil.copytree(self.tmp, self.keep, dirs_exist_ok=True)
        shutil.rmtree(self.tmp, ignore_errors=True)


def summary(st):
    if not st:
        return "none"
    keep = {k: st.get(k) for k in ("frame", "title", "selection", "history", "status", "focus", "document", "dialog", "viewport")}
    # The text of the fields that have text (what was typed), and the last messages.
    keep["fields"] = {k: v["text"] for k, v in st.get("widgets", {}).items() if v.get("text") and (k.startswith("dialog.") or k == st.get("focus", {}).get("item"))}
    keep["messages"] = st.get("messages", [])[-3:]
    return json.dumps(keep)[:2500]
