#include "engine/scene/strip_path.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace illum {

glm::dvec3 catmullRom(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                      const glm::dvec3& p3, double t) {
    glm::dvec3 a = 2.0 * p1, b = p2 - p0, c = 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3,
               d = 3.0 * p1 - p0 - 3.0 * p2 + p3;
    return 0.5 * (a + t * (b + t * (c + t * d)));
}

glm::dvec3 reflectedNeighbour(const glm::dvec3& end, const glm::dvec3& next) {
    return 2.0 * end - next;
}

namespace {

// Halves [t0, t1] until the curve's midpoint lies within the tolerance of the chord (at
// least twice, so that an S-shaped span whose midpoint falls on its chord is split);
// calls emit(t, point) for each chord's end after t0, in order.
template <typename Curve, typename Emit>
void flatten(const Curve& curve, double t0, const glm::dvec3& from, double t1,
             const glm::dvec3& to, int depth, Emit&& emit) {
    double middle = 0.5 * (t0 + t1);
    glm::dvec3 onCurve = curve(middle);
    double deviation = glm::length(onCurve - 0.5 * (from + to));
    bool flat =
        depth >= 2 && deviation <= StripPath::kChordTolerance * glm::length(to - from);
    if (flat || depth >= 24) {
        emit(t1, to);
        return;
    }
    flatten(curve, t0, from, middle, onCurve, depth + 1, emit);
    flatten(curve, middle, onCurve, t1, to, depth + 1, emit);
}

double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    glm::dvec3 ab = b - a;
    double squared = glm::dot(ab, ab);
    double f = squared > 0.0 ? std::clamp(glm::dot(p - a, ab) / squared, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + f * ab));
}

double distanceToPolyline(const glm::dvec3& p, std::span<const glm::dvec3> polyline) {
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < polyline.size(); ++i)
        nearest = std::min(nearest, distanceToSegment(p, polyline[i], polyline[i + 1]));
    return nearest;
}

}  // namespace

StripPath::StripPath(std::span<const Vec3> points, StripCurve curve,
                     std::span<const Color> intensities) {
    if (points.size() < 2)
        throw std::invalid_argument("a strip needs two points or more");
    if (intensities.size() != 1 && intensities.size() != points.size())
        throw std::invalid_argument("a strip needs one intensity, or one per point");
    auto intensityAt = [&](size_t i) {
        return intensities.size() == 1 ? intensities[0] : intensities[i];
    };
    std::vector<glm::dvec3> p(points.begin(), points.end());
    vertices_.push_back(p[0]);
    intensities_.push_back(intensityAt(0));
    for (size_t i = 0; i + 1 < p.size(); ++i) {
        Color from = intensityAt(i), to = intensityAt(i + 1);
        if (curve == StripCurve::Polyline) {
            vertices_.push_back(p[i + 1]);
            intensities_.push_back(to);
            continue;
        }
        glm::dvec3 before = i > 0 ? p[i - 1] : reflectedNeighbour(p[0], p[1]);
        glm::dvec3 after =
            i + 2 < p.size() ? p[i + 2] : reflectedNeighbour(p[i + 1], p[i]);
        auto span = [&](double t) {
            return catmullRom(before, p[i], p[i + 1], after, t);
        };
        flatten(span, 0.0, p[i], 1.0, p[i + 1], 0, [&](double t, const glm::dvec3& at) {
            vertices_.push_back(at);
            intensities_.push_back(from + float(t) * (to - from));
        });
    }
    for (const Color& c : intensities_)
        peakIntensity_ = std::max({peakIntensity_, c.r, c.g, c.b});
    arcLength_.push_back(0.0);
    for (size_t k = 1; k < vertices_.size(); ++k)
        arcLength_.push_back(arcLength_.back() +
                             glm::length(vertices_[k] - vertices_[k - 1]));
    size_t buckets = chordCount();
    for (size_t b = 0, k = 0; b < buckets; ++b) {
        // Chord k + 1 starts in an earlier bucket, so before any s in bucket b (the
        // bucket of x, computed as at() does, grows with x): at() never walks back.
        while (k + 1 < chordCount() &&
               size_t(arcLength_[k + 1] / length() * double(buckets)) < b)
            ++k;
        firstChord_.push_back(uint32_t(k));
    }
    if (chordCount() <= kOutlineChords) {
        outline_ = vertices_;
        return;
    }
    for (size_t i = 0; i <= kOutlineChords; ++i)
        outline_.push_back(
            glm::dvec3(at(length() * double(i) / kOutlineChords).position));
    // d(P, path) >= d(P, outline) - max over the path's points q of d(q, outline) (the
    // triangle inequality), and a point of a chord is within half the chord of an end.
    double longestChord = 0.0;
    for (size_t k = 1; k < vertices_.size(); ++k)
        longestChord = std::max(longestChord, arcLength_[k] - arcLength_[k - 1]);
    for (const glm::dvec3& v : vertices_)
        outlineSlack_ = std::max(outlineSlack_, distanceToPolyline(v, outline_));
    outlineSlack_ += 0.5 * longestChord;
}

double StripPath::distanceBound(const Vec3& point) const {
    return std::max(distanceToPolyline(glm::dvec3(point), outline_) - outlineSlack_, 0.0);
}

StripPoint StripPath::at(double s) const {
    s = std::clamp(s, 0.0, length());
    // The chord [k, k + 1] that holds s: the last k <= chordCount() - 1 with
    // arcLength_[k] <= s, from its bucket's first chord on.
    size_t buckets = firstChord_.size();
    size_t bucket = std::min(buckets - 1, size_t(s / length() * double(buckets)));
    size_t k = firstChord_[bucket];
    while (k + 1 < chordCount() && arcLength_[k + 1] <= s) ++k;
    double chord = arcLength_[k + 1] - arcLength_[k];
    double f = chord > 0.0 ? (s - arcLength_[k]) / chord : 0.0;
    glm::dvec3 position = vertices_[k] + f * (vertices_[k + 1] - vertices_[k]);
    return {Vec3(position), intensityOnChord(k, float(f))};
}

}  // namespace illum
