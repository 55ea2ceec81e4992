#pragma once
// The raster path's geometry stages: projecting with the shared Camera, clipping against
// a near plane, and scan conversion by Lecture 07 §IX.B-iii (values interpolated along
// each edge per scanline, then along each span per pixel, both updated incrementally).
// No shading here: render_raster.cpp shades the spans with the shared core.
//
// Conventions:
// - Film coordinates are the Camera's: pixel (0, 0) is the top-left corner, x right,
//   y down, pixel centres at (x + 0.5, y + 0.5). A point P projects to (x, y) with
//   P - eye = w (filmOrigin + x filmRight + y filmDown), so the primary ray of (x, y)
//   passes through P. w > 0 in front of the eye; since filmOrigin's forward component is
//   1 and filmRight, filmDown have none, w is P's depth along the viewing axis, and
//   |P - eye| = w |filmOrigin + x filmRight + y filmDown|.
// - Scan conversion samples a grid `columns` times finer than the film across and `rows`
//   times down: sample (i, j) is at film position ((i + 0.5) / columns,
//   (j + 0.5) / rows); one column and one row are the pixel centres.
// - Fill rule: top-left. A sample centre is covered when it lies inside, on a left edge
//   or on a horizontal top edge; not on a right or bottom edge. Each edge is walked from
//   its upper end with the same arithmetic in every triangle using it, so two triangles
//   sharing an edge cover each sample next to it exactly once.

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/scene.h"  // Interpolation

namespace illum {

// Interpolation (scene.h), Lecture 07 §IX.B: linear in screen space as the chapter draws
// it, or perspective-correct (attribute / w and 1 / w linear in screen space, divided per
// pixel).

// Camera-space coordinates of a point: film position times w, and w (see above).
struct Homogeneous {
    double xw, yw, w;
};

// The projection that inverts Camera::primaryDirection (computed in double).
class FilmProjection {
  public:
    FilmProjection(const Vec3& eye, const Vec3& filmOrigin, const Vec3& filmRight,
                   const Vec3& filmDown);

    Homogeneous project(const Vec3& point) const;
    // filmOrigin + x filmRight + y filmDown: the unnormalized primary direction.
    glm::dvec3 rayDirection(double filmX, double filmY) const {
        return origin_ + filmX * right_ + filmY * down_;
    }
    // |P - eye| for the point at depth w on the primary ray of (filmX, filmY).
    double eyeDistance(double filmX, double filmY, double w) const {
        return w * glm::length(rayDirection(filmX, filmY));
    }

  private:
    glm::dvec3 eye_, origin_, right_, down_;
    glm::dmat3 eyeFromFilm_;  // columns: origin, right, down; project() inverts it
};

// A corner of a clipped polygon: its camera-space coordinates and its barycentric
// weights on the original triangle's corners (to interpolate vertex attributes in 3D).
struct ClipVertex {
    Homogeneous position;
    glm::dvec3 weights;
};

// Sutherland-Hodgman against the plane w = nearDepth: the part of the triangle with
// w >= nearDepth, as 0 (all behind), 3 or 4 corners in the triangle's order. A corner
// on the plane gets w = nearDepth exactly. The crossing of an edge is computed from its
// endpoints in an order fixed by their scene positions `corners`, so a clipped edge that
// two triangles share gets the same point in both.
int clipToNearPlane(const Homogeneous (&projected)[3], const Vec3 (&corners)[3],
                    double nearDepth, ClipVertex (&polygon)[4]);

// A triangle corner for scan conversion: film position and 1 / w.
struct ScanVertex {
    double x, y;
    double inverseW;
};

// One scanline's covered samples [xBegin, xEnd) of row y, with the interpolated values
// at sample xBegin and their change per sample (I5 - I4) / (x5 - x4). values[0] is 1 / w;
// values[1 + k] is attribute k, divided by w for perspective-correct interpolation.
struct Span {
    int y, xBegin, xEnd;
    std::span<const double> values, steps;
    Interpolation interpolation;
};

// Walks a span sample by sample, adding the steps (ΔI/Δx per pixel).
class SpanWalker {
  public:
    explicit SpanWalker(const Span& span)
        : values_(span.values.begin(), span.values.end()),
          steps_(span.steps),
          perspective_(span.interpolation == Interpolation::Perspective) {}

    double inverseW() const { return values_[0]; }
    double w() const { return 1.0 / values_[0]; }
    // Attribute k at the current sample.
    float attribute(size_t k) const {
        return float(perspective_ ? values_[k + 1] / values_[0] : values_[k + 1]);
    }
    void advance() {
        for (size_t k = 0; k < values_.size(); ++k) values_[k] += steps_[k];
    }

  private:
    std::vector<double> values_;
    std::span<const double> steps_;
    bool perspective_;
};

// Scan conversion of one triangle into the rows [rowBegin, rowEnd) of a sample grid
// `width` samples wide (see the conventions above). `attributes[c]` holds the
// `attributeCount` attribute values of corner c. Calls `emit` once per non-empty span,
// top to bottom. Keeps its buffers between calls; one converter per thread.
class ScanConverter {
  public:
    void scan(const ScanVertex (&corners)[3], const float* const (&attributes)[3],
              size_t attributeCount, Interpolation interpolation, double columns,
              double rows, int rowBegin, int rowEnd, int width,
              const std::function<void(const Span&)>& emit);

  private:
    // One edge walked down the scanlines: x and the values at the current row's centre,
    // and their change per row (ΔI/Δy).
    struct Edge {
        double x = 0.0, dx = 0.0;
        std::vector<double> values, steps;
    };
    void startEdge(int top, int bottom, int row, Edge& edge) const;
    static void stepEdge(Edge& edge);
    void emitSpan(int row, const Edge& left, const Edge& right,
                  Interpolation interpolation, int width,
                  const std::function<void(const Span&)>& emit);

    double x_[3] = {}, y_[3] = {};
    std::vector<double> cornerValues_[3];
    Edge long_, short_;
    std::vector<double> spanValues_, spanSteps_;
};

// The first sample index i with centre i + 0.5 >= coordinate, clamped to [0, count]:
// the samples with centres in [a, b) are [firstSampleAtOrAfter(a),
// firstSampleAtOrAfter(b)).
int firstSampleAtOrAfter(double coordinate, int count);

}  // namespace illum
