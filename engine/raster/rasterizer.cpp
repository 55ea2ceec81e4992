#include "engine/raster/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace illum {

FilmProjection::FilmProjection(const Vec3& eye, const Vec3& filmOrigin,
                               const Vec3& filmRight, const Vec3& filmDown)
    : eye_(eye),
      origin_(filmOrigin),
      right_(filmRight),
      down_(filmDown),
      eyeFromFilm_(glm::inverse(glm::dmat3(origin_, right_, down_))) {}

Homogeneous FilmProjection::project(const Vec3& point) const {
    // P - eye = w origin + (x w) right + (y w) down, solved for (w, x w, y w).
    glm::dvec3 solved = eyeFromFilm_ * (glm::dvec3(point) - eye_);
    return Homogeneous{solved.y, solved.z, solved.x};
}

namespace {

bool lexicographicallyLess(const Vec3& a, const Vec3& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

glm::dvec3 cornerWeights(int corner) {
    glm::dvec3 weights(0.0);
    weights[corner] = 1.0;
    return weights;
}

// Where edge (i, j) crosses w = nearDepth, computed from its endpoints in a fixed order.
ClipVertex crossing(const Homogeneous (&projected)[3], const Vec3 (&corners)[3], int i,
                    int j, double nearDepth) {
    if (lexicographicallyLess(corners[j], corners[i])) std::swap(i, j);
    const Homogeneous& a = projected[i];
    const Homogeneous& b = projected[j];
    double t = (nearDepth - a.w) / (b.w - a.w);
    Homogeneous position{a.xw + t * (b.xw - a.xw), a.yw + t * (b.yw - a.yw), nearDepth};
    glm::dvec3 wa = cornerWeights(i), wb = cornerWeights(j);
    return ClipVertex{position, wa + t * (wb - wa)};
}

}  // namespace

int clipToNearPlane(const Homogeneous (&projected)[3], const Vec3 (&corners)[3],
                    double nearDepth, ClipVertex (&polygon)[4]) {
    int count = 0;
    for (int i = 0; i < 3; ++i) {
        int j = (i + 1) % 3;
        bool insideI = projected[i].w >= nearDepth, insideJ = projected[j].w >= nearDepth;
        if (insideI) polygon[count++] = ClipVertex{projected[i], cornerWeights(i)};
        if (insideI != insideJ)
            polygon[count++] = crossing(projected, corners, i, j, nearDepth);
    }
    return count;
}

int firstSampleAtOrAfter(double coordinate, int count) {
    double index = std::ceil(coordinate - 0.5);
    if (!(index > 0.0)) return 0;
    if (index >= double(count)) return count;
    return int(index);
}

void ScanConverter::scan(const ScanVertex (&corners)[3],
                         const float* const (&attributes)[3], size_t attributeCount,
                         Interpolation interpolation, double columns, double rows,
                         int rowBegin, int rowEnd, int width,
                         const std::function<void(const Span&)>& emit) {
    // Corners sorted top to bottom: v0 (smallest y), v1, v2; v0 -> v2 is the long edge.
    int order[3] = {0, 1, 2};
    if (corners[order[1]].y < corners[order[0]].y) std::swap(order[0], order[1]);
    if (corners[order[2]].y < corners[order[1]].y) std::swap(order[1], order[2]);
    if (corners[order[1]].y < corners[order[0]].y) std::swap(order[0], order[1]);
    bool perspective = interpolation == Interpolation::Perspective;
    for (int c = 0; c < 3; ++c) {
        const ScanVertex& corner = corners[order[c]];
        x_[c] = corner.x * columns;
        y_[c] = corner.y * rows;
        std::vector<double>& values = cornerValues_[c];
        values.resize(1 + attributeCount);
        values[0] = corner.inverseW;
        for (size_t k = 0; k < attributeCount; ++k) {
            double a = attributes[order[c]][k];
            values[1 + k] = perspective ? a * corner.inverseW : a;
        }
    }
    // Which side v1 lies on (y grows downwards): to the right of the long edge when > 0.
    double side = (x_[1] - x_[0]) * (y_[2] - y_[0]) - (y_[1] - y_[0]) * (x_[2] - x_[0]);
    if (!(side != 0.0) || !std::isfinite(side)) return;  // no area, or not finite
    bool longIsLeft = side > 0.0;

    // Rows whose centres lie in [y0, y2): upper part to y1 (edges v0v2, v0v1), lower
    // part from y1 (edges v0v2, v1v2). Each edge starts at its first row in the band.
    int row = std::max(firstSampleAtOrAfter(y_[0], rowEnd), rowBegin);
    int middle = firstSampleAtOrAfter(y_[1], rowEnd);
    int end = firstSampleAtOrAfter(y_[2], rowEnd);
    if (row >= end) return;
    startEdge(0, 2, row, long_);
    auto walk = [&](int untilRow) {
        for (; row < untilRow; ++row) {
            emitSpan(row, longIsLeft ? long_ : short_, longIsLeft ? short_ : long_,
                     interpolation, width, emit);
            stepEdge(long_);
            stepEdge(short_);
        }
    };
    if (row < std::min(middle, end)) {
        startEdge(0, 1, row, short_);
        walk(std::min(middle, end));
    }
    if (row < end) {
        startEdge(1, 2, row, short_);
        walk(end);
    }
}

// Lecture 07 §IX.B-iii: I_4 on the edge at the row's centre, then ΔI/Δy per scanline.
void ScanConverter::startEdge(int top, int bottom, int row, Edge& edge) const {
    double dy = y_[bottom] - y_[top];
    double offset = double(row) + 0.5 - y_[top];
    edge.dx = (x_[bottom] - x_[top]) / dy;
    edge.x = x_[top] + offset * edge.dx;
    const std::vector<double>& a = cornerValues_[top];
    const std::vector<double>& b = cornerValues_[bottom];
    edge.values.resize(a.size());
    edge.steps.resize(a.size());
    for (size_t k = 0; k < a.size(); ++k) {
        edge.steps[k] = (b[k] - a[k]) / dy;
        edge.values[k] = a[k] + offset * edge.steps[k];
    }
}

void ScanConverter::stepEdge(Edge& edge) {
    edge.x += edge.dx;
    for (size_t k = 0; k < edge.values.size(); ++k) edge.values[k] += edge.steps[k];
}

// Lecture 07 §IX.B-iii: I_p from I_4 at x_4 and I_5 at x_5, stepping (I5 - I4)/(x5 - x4)
// per pixel. Samples with centres in [x_4, x_5): the left edge is in, the right out.
void ScanConverter::emitSpan(int row, const Edge& left, const Edge& right,
                             Interpolation interpolation, int width,
                             const std::function<void(const Span&)>& emit) {
    int xBegin = firstSampleAtOrAfter(left.x, width);
    int xEnd = firstSampleAtOrAfter(right.x, width);
    if (xBegin >= xEnd) return;
    double length = right.x - left.x;  // > 0: a sample centre lies in [x_4, x_5)
    double offset = double(xBegin) + 0.5 - left.x;
    size_t count = left.values.size();
    spanValues_.resize(count);
    spanSteps_.resize(count);
    for (size_t k = 0; k < count; ++k) {
        spanSteps_[k] = (right.values[k] - left.values[k]) / length;
        spanValues_[k] = left.values[k] + offset * spanSteps_[k];
    }
    emit(Span{row, xBegin, xEnd, spanValues_, spanSteps_, interpolation});
}

}  // namespace illum
