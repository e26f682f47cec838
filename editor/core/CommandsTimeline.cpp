// The timeline's commands: the transport, keys (at the playhead, the selected ones, their
// interpolation and tangents), tracks and spreads, and the timeline panel's views.
#include <algorithm>

#include "CommandHelpers.h"

namespace scree::editor {

using namespace cmd;

namespace {
std::string needsKeys(const Session& s, const CommandArgs&) { return s.timeline.keys.empty() ? "select keys in the timeline first" : ""; }
std::string needsAddress(const CommandArgs& a) { return needsArgs(a, 1, "a property's address"); }
Result<Address> resolved(Session& s, const std::string& text) { return s.world().resolve(text); }
Status interp(Session& s, KeyInterp k) {
    const std::vector<KeyRef> keys = s.selectedKeyRefs();
    return s.applyTimeline(withInterp(s.scene().timeline, keys, k, s.scene()), "Interpolation");
}
float playEnd(const Timeline& tl, bool start) {
    if (tl.loop.y > tl.loop.x) return start ? tl.loop.x : tl.loop.y;
    return start ? 0.f : tl.duration;
}
}  // namespace

void registerTimelineCommands(CommandRegistry& r) {
    // [SECTION] Transport
    Command play;
    play.id = "timeline.play", play.label = "Play / pause", play.help = "Play at the scene's frame rate (frames are dropped, time is not slowed)";
    play.keys = {"Space"};
    play.checked = [](const Session& s) { return s.timeline.play.playing; };
    play.run = [](Session& s, const CommandArgs& a) {
        const bool want = a.empty() ? !s.timeline.play.playing : a[0] == "on";
        if (want != s.timeline.play.playing) s.togglePlay();
        return okStatus();
    };
    r.add(play);
    add(r, "timeline.pause", "Pause", "Stop playback where it is", {},
        [](Session& s, const CommandArgs&) { return s.timeline.play.playing ? (s.togglePlay(), okStatus()) : okStatus(); });
    add(r, "timeline.prev_frame", "A frame back", "The playhead a frame back", {"Left"}, [](Session& s, const CommandArgs&) { return s.stepFrames(-1), okStatus(); });
    add(r, "timeline.next_frame", "A frame on", "The playhead a frame on", {"Right"}, [](Session& s, const CommandArgs&) { return s.stepFrames(1), okStatus(); });
    add(r, "timeline.back_ten", "Ten frames back", "The playhead ten frames back", {"Shift+Left"}, [](Session& s, const CommandArgs&) { return s.stepFrames(-10), okStatus(); });
    add(r, "timeline.forward_ten", "Ten frames on", "The playhead ten frames on", {"Shift+Right"}, [](Session& s, const CommandArgs&) { return s.stepFrames(10), okStatus(); });
    add(r, "timeline.step", "Step frames", "N: the playhead N frames on (negative: back)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<float> n = number(a, 0);
            if (!n) return n.takeError();
            return s.stepFrames(int(*n)), okStatus();
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 1, "a number of frames"); }, "N");
    add(r, "timeline.start", "To the start", "The playhead to the start (of the loop)", {},
        [](Session& s, const CommandArgs&) { return s.timeline.play.playing = false, s.setPlayhead(playEnd(s.scene().timeline, true)), okStatus(); });
    add(r, "timeline.end", "To the end", "The playhead to the end (of the loop)", {},
        [](Session& s, const CommandArgs&) { return s.timeline.play.playing = false, s.setPlayhead(playEnd(s.scene().timeline, false)), okStatus(); });
    add(r, "timeline.playhead", "Move the playhead", "T: seconds (the document does not change)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<float> t = number(a, 0);
            if (!t) return t.takeError();
            s.timeline.play.playing = false;
            return s.setPlayhead(*t), okStatus();
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 1, "a time"); }, "T");
    Command loop;
    loop.id = "timeline.loop", loop.label = "Loop", loop.help = "Playback starts again at the end (of the loop range)";
    loop.checked = [](const Session& s) { return s.timeline.play.loop; };
    loop.run = [](Session& s, const CommandArgs& a) {
        s.timeline.play.loop = a.empty() ? !s.timeline.play.loop : a[0] == "on";
        return okStatus();
    };
    r.add(loop);
    add(r, "timeline.speed", "Playback speed", "S: 0.25 to 4 times the scene's rate", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<float> v = number(a, 0);
            if (!v) return v.takeError();
            s.timeline.play.speed = *v;
            return okStatus();
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 1, "a speed"); }, "S");

    // [SECTION] Keys
    add(r, "timeline.key_selection", "Key the selection", "K: the selection's animated properties (or its coverage) at the playhead", {"K"},
        [](Session& s, const CommandArgs&) { return s.keySelection(); }, needsSelection, "", true);
    add(r, "timeline.key", "Key a property", "ADDRESS [VALUE...]: a key at the playhead, of the value given or the one the property has there", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<Address> at = resolved(s, a[0]);
            if (!at) return at.takeError();
            if (a.size() < 2) return s.keyProperty(*at);
            Result<const Property*> p = propertyOf(*at);
            if (!p) return p.takeError();
            Result<PropValue> v = parseValue(*p, a, 1);
            if (!v) return v.takeError();
            const Timeline& tl = s.scene().timeline;
            return s.applyTimeline(withKey(tl, s.scene(), at->str(), snapToFrame(tl, s.world().time()), *v), "Key " + at->property);
        },
        [](const Session&, const CommandArgs& a) { return needsAddress(a); }, "ADDRESS [VALUE...]", true);
    add(r, "timeline.delete_key_at", "Delete the key at the playhead", "ADDRESS: its key within half a frame of the playhead", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<Address> at = resolved(s, a[0]);
            if (!at) return at.takeError();
            return s.deleteKeyAt(*at);
        },
        [](const Session&, const CommandArgs& a) { return needsAddress(a); }, "ADDRESS", true);
    Command del;
    del.id = "timeline.delete_keys", del.label = "Delete keys", del.help = "The selected keys (a track left without keys goes)";
    del.keys = {"Delete"}, del.where = KeyContext::Timeline, del.editsDocument = true, del.disabled = needsKeys;
    del.run = [](Session& s, const CommandArgs&) {
        Status st = s.applyTimeline(withoutKeys(s.scene().timeline, s.selectedKeyRefs()), "Delete keys");
        if (st) s.timeline.keys.clear();
        return st;
    };
    r.add(del);
    add(r, "timeline.delete_track", "Delete a track", "ADDRESS: every key of its track (the track goes)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<Address> at = resolved(s, a[0]);
            if (!at) return at.takeError();
            const Timeline& tl = s.scene().timeline;
            const int ti = trackIndex(tl, at->str());
            if (ti < 0) return makeError("no track on " + a[0]);
            std::vector<KeyRef> all;
            for (size_t k = 0; k < tl.tracks[size_t(ti)].keys.size(); ++k) all.push_back({size_t(ti), k});
            return s.applyTimeline(withoutKeys(tl, all), "Delete keys");
        },
        [](const Session&, const CommandArgs& a) { return needsAddress(a); }, "ADDRESS", true);
    add(r, "timeline.interp_constant", "Constant", "The selected keys hold until the next", {}, [](Session& s, const CommandArgs&) { return interp(s, KeyInterp::Constant); }, needsKeys, "", true);
    add(r, "timeline.interp_linear", "Linear", "Straight lines between the selected keys", {}, [](Session& s, const CommandArgs&) { return interp(s, KeyInterp::Linear); }, needsKeys, "", true);
    add(r, "timeline.interp_bezier", "Bezier", "Smooth curves through the selected keys", {}, [](Session& s, const CommandArgs&) { return interp(s, KeyInterp::Bezier); }, needsKeys, "", true);
    add(r, "timeline.auto_tangents", "Automatic tangents", "The selected keys' tangents back to automatic (clamped: no overshoot)", {},
        [](Session& s, const CommandArgs&) {
            Timeline n = s.scene().timeline;
            for (const KeyRef& k : s.selectedKeyRefs()) n = withSlopes(n, k, std::nullopt, std::nullopt);
            return s.applyTimeline(n, "Automatic tangents");
        }, needsKeys, "", true);
    add(r, "timeline.spread", "Spread a track", "ADDRESS FIELD DURATION [reverse]: a layer track plays out over its rocks", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<Address> at = resolved(s, a[0]);
            if (!at) return at.takeError();
            const Timeline& tl = s.scene().timeline;
            const int ti = trackIndex(tl, at->str());
            if (ti < 0) return makeError("no track on " + a[0]);
            Timeline n = tl;
            Spread& sp = n.tracks[size_t(ti)].spread;
            bool found = false;
            for (const EnumName& e : spreadFieldNames())
                if (a[1] == e.name) sp.field = SpreadField(e.value), found = true;
            if (!found) return makeError("\"" + a[1] + "\" is not a spread field");
            Result<float> d = number(a, 2);
            if (!d) return d.takeError();
            sp.duration = *d;
            sp.reverse = a.size() > 3 && a[3] == "reverse";
            Status st = s.applyTimeline(n, "Spread");
            if (st) s.timeline.curveTrack = at->str();
            return st;
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 3, "an address, a field and a duration"); }, "ADDRESS FIELD DURATION [reverse]", true);

    // [SECTION] Views
    Command whole;
    whole.id = "timeline.view_all", whole.label = "Whole duration", whole.help = "Home over the timeline: the ruler shows the whole duration";
    whole.keys = {"Home"}, whole.where = KeyContext::Timeline;
    whole.run = [](Session& s, const CommandArgs&) { return s.timeline.ruler = {}, okStatus(); };
    r.add(whole);
    add(r, "timeline.view", "Ruler range", "T0 T1 | all: the part of the timeline the ruler shows", {},
        [](Session& s, const CommandArgs& a) -> Status {
            if (a[0] == "all") return s.timeline.ruler = {}, okStatus();
            Result<float> t0 = number(a, 0), t1 = number(a, 1);
            if (!t0) return t0.takeError();
            if (!t1) return t1.takeError();
            s.timeline.ruler = resolvedView({*t0, *t1}, s.scene().timeline);
            return okStatus();
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 1, "a range or all"); }, "T0 T1 | all");
    Command curves;
    curves.id = "timeline.curves", curves.label = "Curve view", curves.help = "One track's curve with its keys and tangents, instead of the key rows";
    curves.checked = [](const Session& s) { return s.timeline.curves; };
    curves.run = [](Session& s, const CommandArgs& a) {
        s.timeline.curves = a.empty() ? !s.timeline.curves : a[0] == "on";
        return okStatus();
    };
    r.add(curves);
    Command all;
    all.id = "timeline.all_tracks", all.label = "Every track", all.help = "Every track of the level, not only the selection's";
    all.checked = [](const Session& s) { return s.timeline.allTracks; };
    all.run = [](Session& s, const CommandArgs& a) {
        s.timeline.allTracks = a.empty() ? !s.timeline.allTracks : a[0] == "on";
        return okStatus();
    };
    r.add(all);
}

}  // namespace scree::editor
