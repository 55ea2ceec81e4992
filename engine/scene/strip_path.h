#pragma once
// The path of a strip (neon) light, Lecture 07 §II.A's open question ("how to simulate
// light strip / neon lights shaped nonuniformly"): the polyline through its points, or
// the uniform Catmull-Rom curve through them, the curve Embree's round Catmull-Rom
// geometry draws. A curve is flattened into chords, each within kChordTolerance of the
// curve. Along the path, the intensity per unit length goes linearly between the points
// (in the curve's parameter on a smooth path). The path is sampled by arc length.

#include <cstdint>
#include <span>
#include <vector>

#include "engine/math/types.h"

namespace illum {

enum class StripCurve { Polyline, Smooth };

// Uniform Catmull-Rom on the span from p1 (t = 0) to p2 (t = 1), with p0 and p3 its
// neighbours: C(t) = 1/2 [2 p1 + (p2 - p0) t + (2 p0 - 5 p1 + 4 p2 - p3) t^2
//                         + (3 p1 - p0 - 3 p2 + p3) t^3].
glm::dvec3 catmullRom(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                      const glm::dvec3& p3, double t);

// The neighbours of the end points: reflections, p_-1 = 2 p_0 - p_1, so that the curve
// leaves p_0 towards p_1 (C'(0) = p_1 - p_0).
glm::dvec3 reflectedNeighbour(const glm::dvec3& end, const glm::dvec3& next);

struct StripPoint {
    Vec3 position;
    Color intensity;  // per unit length
};

class StripPath {
  public:
    // The largest distance of the curve's midpoint from its chord, relative to the chord:
    // arc length along the chords is then within 8/3 1e-6 of the curve's, and a point on
    // a chord within 1e-3 of a chord's length from the curve.
    static constexpr double kChordTolerance = 1e-3;

    // `points`: at least 2. `intensities`: one for the whole path, or one per point.
    StripPath(std::span<const Vec3> points, StripCurve curve,
              std::span<const Color> intensities);

    double length() const { return arcLength_.back(); }
    size_t chordCount() const { return vertices_.size() - 1; }

    // The point at arc length `s`, clamped to [0, length()].
    StripPoint at(double s) const;

    // The chords' ends, in order (chordCount() + 1): the tube's centre line.
    std::span<const glm::dvec3> vertices() const { return vertices_; }

    // The intensity per unit length a fraction `f` along chord `chord`.
    Color intensityOnChord(size_t chord, float f) const {
        return intensities_[chord] + f * (intensities_[chord + 1] - intensities_[chord]);
    }

    // The largest component of the intensity anywhere along the path (> 0 unless the
    // strip is black): what a tube hit is divided by, so found once here.
    float peakIntensity() const { return peakIntensity_; }

    // A lower bound on the distance from `point` to the path, from its outline (at most
    // kOutlineChords chords through points of the path, equally spaced by arc length)
    // less the outline's largest distance from the path: O(kOutlineChords) per call,
    // whatever the strip's chord count. 0 on or near the tube's axis.
    double distanceBound(const Vec3& point) const;

    static constexpr size_t kOutlineChords = 16;

  private:
    std::vector<glm::dvec3> vertices_;  // chord ends, in order
    std::vector<Color> intensities_;    // at each vertex
    std::vector<double> arcLength_;     // from the start to each vertex
    // at()'s search: bucket b of chordCount() equal stretches of the length starts in
    // chord firstChord_[b], so a lookup walks a chord or two instead of bisecting.
    std::vector<uint32_t> firstChord_;
    std::vector<glm::dvec3> outline_;  // distanceBound's chords' ends
    double outlineSlack_ = 0.0;        // the outline's distance from the path, at most
    float peakIntensity_ = 0.0f;
};

}  // namespace illum
