#include "anim/Curve.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace scree {

namespace {
constexpr float kDeg = 57.29577951308232f;

const EnumName kKeyInterp[] = {{"constant", int(KeyInterp::Constant)}, {"linear", int(KeyInterp::Linear)}, {"bezier", int(KeyInterp::Bezier)}};
const EnumName kSpreadFields[] = {{"none", int(SpreadField::None)},           {"random", int(SpreadField::Random)},
                                  {"altitude", int(SpreadField::Altitude)},   {"direction", int(SpreadField::Direction)},
                                  {"point", int(SpreadField::Point)},         {"image", int(SpreadField::Image)}};

std::string num(float x) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", double(x));
    return b;
}

// Automatic clamped slopes of one scalar sequence (values v at times t), Fritsch-Carlson limited.
void autoSlopes(const std::vector<float>& t, const std::vector<float>& v, std::vector<float>& m) {
    const size_t n = t.size();
    m.assign(n, 0.f);
    for (size_t i = 1; i + 1 < n; ++i) {
        const float d0 = (v[i] - v[i - 1]) / (t[i] - t[i - 1]);
        const float d1 = (v[i + 1] - v[i]) / (t[i + 1] - t[i]);
        if (!(d0 * d1 > 0.f)) continue;  // an extremum or a flat side: flat
        float s = (v[i + 1] - v[i - 1]) / (t[i + 1] - t[i - 1]);
        const float limit = 3.f * std::min(std::fabs(d0), std::fabs(d1));
        s = std::copysign(std::min(std::fabs(s), limit), d0);
        m[i] = s;
    }
}

glm::vec3 slerp(const glm::vec3& a, const glm::vec3& b, float f) {
    const float c = std::clamp(glm::dot(a, b), -1.f, 1.f);
    const float angle = std::acos(c);
    if (angle < 1e-6f) return a;
    glm::vec3 axisB = b - a * c;  // b's part orthogonal to a
    if (glm::length(axisB) < 1e-6f) {
        // Opposite keys: turn about any axis orthogonal to a.
        glm::vec3 o = std::fabs(a.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        axisB = o - a * glm::dot(a, o);
    }
    axisB = glm::normalize(axisB);
    return glm::normalize(a * std::cos(angle * f) + axisB * std::sin(angle * f));
}
}  // namespace

std::span<const EnumName> keyInterpNames() { return kKeyInterp; }
std::span<const EnumName> spreadFieldNames() { return kSpreadFields; }

bool Key::operator==(const Key& o) const {
    auto sameOpt = [](const std::optional<glm::vec3>& a, const std::optional<glm::vec3>& b) {
        return a.has_value() == b.has_value() && (!a || sameValue(PropValue(*a), PropValue(*b)));
    };
    return sameValue(PropValue(time), PropValue(o.time)) && sameValue(value, o.value) && interp == o.interp &&
           sameOpt(inSlope, o.inSlope) && sameOpt(outSlope, o.outSlope);
}

float hermite(float p0, float m0, float p1, float m1, float h, float s) {
    const float s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * h * m1;
}

static Status checkTimes(const std::vector<Key>& keys) {
    if (keys.empty()) return makeError("a track needs at least one key");
    if (keys.size() > kMaxKeysPerTrack) return makeError(std::to_string(keys.size()) + " keys, over the limit of " + std::to_string(kMaxKeysPerTrack));
    for (size_t i = 0; i < keys.size(); ++i) {
        if (!std::isfinite(keys[i].time)) return makeError("keys[" + std::to_string(i) + "]: time is not a finite number");
        if (i > 0 && keys[i].time == keys[i - 1].time)
            return makeError("keys[" + std::to_string(i) + "]: duplicate time " + num(keys[i].time));
        if (i > 0 && keys[i].time < keys[i - 1].time)
            return makeError("keys[" + std::to_string(i) + "]: out of order (time " + num(keys[i].time) + " after " + num(keys[i - 1].time) + ")");
        for (const auto* s : {&keys[i].inSlope, &keys[i].outSlope})
            if (*s && !(std::isfinite((**s).x) && std::isfinite((**s).y) && std::isfinite((**s).z)))
                return makeError("keys[" + std::to_string(i) + "]: a slope is not a finite number");
    }
    return okStatus();
}

Result<Curve> Curve::compileStepped(const std::vector<Key>& keys) {
    if (Status s = checkTimes(keys); !s) return s.takeError();
    Curve c;
    c.mKind = Kind::Stepped;
    for (const Key& k : keys) {
        c.mTimes.push_back(k.time);
        c.mInterp.push_back(KeyInterp::Constant);
        c.mRaw.push_back(k.value);
    }
    return c;
}

Result<Curve> Curve::compile(const std::vector<Key>& keys, const Property& p) {
    if (!p.animatable()) return makeError("property \"" + std::string(p.name) + "\" cannot be animated");
    if (Status s = checkTimes(keys); !s) return s.takeError();
    for (size_t i = 0; i < keys.size(); ++i)
        if (Status s = checkValue(p, keys[i].value); !s) return makeError("keys[" + std::to_string(i) + "].value: " + s.error());
    const bool stepped = p.interp == Interp::Step || p.type == PropType::Bool || p.type == PropType::Int || p.type == PropType::UInt ||
                         p.type == PropType::Enum || p.type == PropType::String || p.type == PropType::Path;
    if (stepped) {
        for (size_t i = 0; i < keys.size(); ++i)
            if (keys[i].interp != KeyInterp::Constant)
                return makeError("keys[" + std::to_string(i) + "].interp: \"" + std::string(p.name) + "\" is stepped: only \"constant\"");
        return compileStepped(keys);
    }
    Curve c;
    const size_t n = keys.size();
    c.mKind = p.interp == Interp::Slerp ? Kind::Direction : Kind::Numeric;
    c.mTimes.resize(n);
    c.mInterp.resize(n);
    c.mValues.resize(n);
    for (size_t i = 0; i < n; ++i) {
        c.mTimes[i] = keys[i].time;
        c.mInterp[i] = keys[i].interp;
        const PropValue& v = keys[i].value;
        if (const float* f = std::get_if<float>(&v)) {
            c.mComps = 1;
            c.mValues[i] = glm::vec3(*f, 0.f, 0.f);
        } else if (const glm::vec2* v2 = std::get_if<glm::vec2>(&v)) {
            c.mComps = 2;
            c.mVec2 = true;
            c.mValues[i] = glm::vec3(*v2, 0.f);
        } else if (const glm::vec3* v3 = std::get_if<glm::vec3>(&v)) {
            c.mComps = 3;
            c.mValues[i] = *v3;
        } else {
            return makeError("keys[" + std::to_string(i) + "].value: not a number or vector");
        }
    }
    c.mIn.assign(n, glm::vec3(0.f));
    c.mOut.assign(n, glm::vec3(0.f));
    if (c.mKind == Kind::Direction) {
        c.mAngle.assign(n, 0.f);
        for (size_t i = 0; i < n; ++i) c.mValues[i] = glm::normalize(c.mValues[i]);
        for (size_t i = 1; i < n; ++i)
            c.mAngle[i] = c.mAngle[i - 1] + std::acos(std::clamp(glm::dot(c.mValues[i - 1], c.mValues[i]), -1.f, 1.f)) * kDeg;
        std::vector<float> m;
        autoSlopes(c.mTimes, c.mAngle, m);
        for (size_t i = 0; i < n; ++i) {
            c.mIn[i].x = keys[i].inSlope ? keys[i].inSlope->x : m[i];
            c.mOut[i].x = keys[i].outSlope ? keys[i].outSlope->x : m[i];
        }
        return c;
    }
    std::vector<float> vals(n), m;
    for (int k = 0; k < c.mComps; ++k) {
        for (size_t i = 0; i < n; ++i) vals[i] = c.mValues[i][k];
        autoSlopes(c.mTimes, vals, m);
        for (size_t i = 0; i < n; ++i) {
            c.mIn[i][k] = keys[i].inSlope ? (*keys[i].inSlope)[k] : m[i];
            c.mOut[i][k] = keys[i].outSlope ? (*keys[i].outSlope)[k] : m[i];
        }
    }
    return c;
}

size_t Curve::segment(float t) const {
    // The last key whose time is <= t (callers have t inside [front, back)).
    return size_t(std::upper_bound(mTimes.begin(), mTimes.end(), t) - mTimes.begin()) - 1;
}

float Curve::numeric(size_t comp, size_t i, float t, const std::vector<float>* values) const {
    auto val = [&](size_t j) { return values ? (*values)[j] : mValues[j][int(comp)]; };
    const float p0 = val(i), p1 = val(i + 1);
    const float h = mTimes[i + 1] - mTimes[i];
    const float s = (t - mTimes[i]) / h;
    switch (mInterp[i]) {
        case KeyInterp::Constant: return p0;
        case KeyInterp::Linear: return p0 + (p1 - p0) * s;
        case KeyInterp::Bezier: {
            const float m0 = values ? mOut[i].x : mOut[i][int(comp)];
            const float m1 = values ? mIn[i + 1].x : mIn[i + 1][int(comp)];
            return hermite(p0, m0, p1, m1, h, s);
        }
    }
    return p0;
}

float Curve::sampleScalar(float t) const {
    if (!(t > mTimes.front())) return mValues.front().x;
    if (!(t < mTimes.back())) return mValues.back().x;
    return numeric(0, segment(t), t, nullptr);
}

glm::vec3 Curve::sampleVec(float t) const {
    if (mKind == Kind::Stepped) return glm::vec3(0.f);
    if (!(t > mTimes.front())) return mValues.front();
    if (!(t < mTimes.back())) return mValues.back();
    const size_t i = segment(t);
    if (mKind == Kind::Direction) {
        const float span = mAngle[i + 1] - mAngle[i];
        if (span < 1e-6f) return mValues[i];
        const float a = numeric(0, i, t, &mAngle);
        const float f = std::clamp((a - mAngle[i]) / span, 0.f, 1.f);
        return slerp(mValues[i], mValues[i + 1], f);
    }
    glm::vec3 r(0.f);
    for (int k = 0; k < mComps; ++k) r[k] = numeric(size_t(k), i, t, nullptr);
    return r;
}

PropValue Curve::sample(float t) const {
    if (mKind == Kind::Stepped) {
        if (!(t > mTimes.front())) return mRaw.front();
        if (!(t < mTimes.back())) return mRaw.back();
        return mRaw[segment(t)];
    }
    const glm::vec3 v = sampleVec(t);
    if (mComps == 1) return PropValue(v.x);
    if (mVec2) return PropValue(glm::vec2(v));
    return PropValue(v);
}

// [SECTION] Tables
namespace {
#define F(T, key, type, member, lo, hi, unit, flags, help) \
    Property { key, PropType::type, SCREE_FIELD(T, member), lo, hi, unit, Interp::None, {}, flags, help }
const Property kTimeline[] = {
    F(Timeline, "duration", Float, duration, 0.001f, 1e6f, "s", 0, "Length of the animation"),
    F(Timeline, "fps", Float, fps, 0.01f, 1000.f, "1/s", 0, "Frames per second (frame N is at N / fps)"),
    F(Timeline, "loop", Range, loop, 0.f, 1e6f, "s", prop::kSkipIfDefault, "Playback loop range; (0, 0): the whole duration"),
    F(Timeline, "time", Float, time, 0.f, 1e6f, "s", 0, "The playhead: what a render without --time shows"),
};
const Property kSpread[] = {
    Property{"field", PropType::Enum, SCREE_FIELD(Spread, field), 0.f, 0.f, "", Interp::None, kSpreadFields, 0,
             "What orders the instances: random, altitude, direction, point or image"},
    F(Spread, "duration", Float, duration, 0.f, 1e6f, "s", 0, "Seconds between the first instance and the last"),
    F(Spread, "reverse", Bool, reverse, 0.f, 0.f, "", prop::kSkipIfDefault, "The last first"),
    F(Spread, "vector", Vec3, vector, -1e6f, 1e6f, "", prop::kSkipIfDefault, "direction: along (x, z); point: from (x, z)"),
    F(Spread, "image", Path, image, 0.f, 0.f, "", prop::kSkipIfEmpty, "image: grey over the terrain, black first"),
};
#undef F
const Timeline kTimelineDefaults{};
const Spread kSpreadDefaults{};
const PropertyTable kTimelineTable{"timeline", kTimeline, &kTimelineDefaults};
const PropertyTable kSpreadTable{"spread", kSpread, &kSpreadDefaults};
static_assert(sizeof(SpreadField) == sizeof(int));
}  // namespace

const PropertyTable& timelineProperties() { return kTimelineTable; }
const PropertyTable& spreadProperties() { return kSpreadTable; }

}  // namespace scree
