// A track's keys as a function of time, compiled once for a property (its type and how it
// interpolates, core/Property.h):
//
//   Numbers, vectors, colours (linear RGB): component-wise. Constant holds until the next key;
//   Linear is a straight line; Bezier is the cubic Hermite segment (a Bézier with its handles a
//   third of the way along the interval) with the keys' slopes — given, or automatic and clamped:
//   the slope through a key is the secant of its neighbours (Catmull-Rom), zero at a local
//   extremum and at the first and last key, and at most three times either neighbouring secant
//   (Fritsch-Carlson), so the curve never overshoots between monotone keys.
//   Directions: along great circles (slerp) between unit keys; a Bezier key eases the angle
//   travelled along the path (the same clamped tangents over the cumulative angle), so the
//   speed is continuous through keys and the value stays unit length.
//   Stepped properties (enums, integers, strings such as a preset's name): Constant.
// Before the first key the value is the first key's; after the last, the last key's.
//
//   Result<Curve> c = Curve::compile(track.keys, *property);
//   PropValue v = c->sample(2.5f);
//   float x = c->sampleScalar(2.5f);   // a Float property, without the variant
#pragma once
#include <vector>

#include "anim/Timeline.h"
#include "core/Result.h"

namespace scree {

class Curve {
public:
    // Checks the keys (times finite and strictly increasing, values of the property's type and
    // range, directions non-zero); the message says what is wrong without a path.
    // `stepped` forces Constant (a property that is not a Property row, such as a preset name).
    static Result<Curve> compile(const std::vector<Key>& keys, const Property& p);
    static Result<Curve> compileStepped(const std::vector<Key>& keys);

    PropValue sample(float t) const;
    float sampleScalar(float t) const;  // Float properties
    glm::vec3 sampleVec(float t) const; // numeric properties as up to three components
    bool isScalar() const { return mKind == Kind::Numeric && mComps == 1 && mFloat; }
    bool isStepped() const { return mKind == Kind::Stepped || (mKind == Kind::Numeric && !mFloat); }
    float start() const { return mTimes.front(); }
    float end() const { return mTimes.back(); }
    size_t keyCount() const { return mTimes.size(); }
    // The slopes in effect at key i (after automatic tangents), per component.
    glm::vec3 inSlope(size_t i) const { return mIn[i]; }
    glm::vec3 outSlope(size_t i) const { return mOut[i]; }

private:
    enum class Kind { Numeric, Direction, Stepped };
    Kind mKind = Kind::Numeric;
    int mComps = 1;       // Numeric: 1..3
    bool mFloat = true;   // Numeric: float components (else an int property, stepped)
    bool mVec2 = false;   // Numeric with 2 components stores a vec2
    std::vector<float> mTimes;
    std::vector<KeyInterp> mInterp;
    std::vector<glm::vec3> mValues;  // Numeric: components; Direction: unit vectors
    std::vector<glm::vec3> mIn, mOut;// slopes (Direction: over the cumulative angle, in x)
    std::vector<float> mAngle;       // Direction: cumulative degrees along the path at each key
    std::vector<PropValue> mRaw;     // Stepped: the keys' values

    size_t segment(float t) const;   // the last key at or before t (t inside the keys)
    float numeric(size_t comp, size_t i, float t, const std::vector<float>* values) const;
};

// The cubic Hermite segment from (0, p0) with slope m0 to (h, p1) with slope m1, at s in [0, 1].
float hermite(float p0, float m0, float p1, float m1, float h, float s);

}  // namespace scree
