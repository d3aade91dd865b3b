// A polygon as triangles: the fan when it is strictly convex, else ear clipping in its plane
// (Newell's normal, the plane projected by dropping the normal's largest axis). The method,
// its degenerate cases and their results: texel/geometry/polygon.hpp.
#include "texel/geometry/polygon.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace texel {

namespace {

// A corner projected into the polygon's plane, counter-clockwise.
struct Point {
  double u, v;
};

// Twice the signed area of the triangle (o, a, b): > 0 when o -> a -> b turns left.
double turn(const Point& o, const Point& a, const Point& b) {
  return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
}

double distance(const Point& a, const Point& b) { return std::hypot(b.u - a.u, b.v - a.v); }

void appendFan(size_t n, std::vector<uint32_t>& triangles) {
  for (uint32_t k = 1; k + 1 < n; ++k) {
    triangles.push_back(0);
    triangles.push_back(k);
    triangles.push_back(k + 1);
  }
}

// The polygon while it is being cut: the remaining corners as a doubly linked ring. A point
// within `tolerance` of a line counts as on it (see polygon.hpp).
class EarClipper {
 public:
  EarClipper(const Point* q, uint32_t* prev, uint32_t* next, size_t n, double tolerance)
      : q_(q), prev_(prev), next_(next), n_(n), tolerance_(tolerance) {}

  void run(std::vector<uint32_t>& triangles) {
    for (uint32_t i = 0; i < n_; ++i) {
      prev_[i] = i == 0 ? uint32_t(n_ - 1) : i - 1;
      next_[i] = i + 1 == n_ ? 0 : i + 1;
    }
    size_t remaining = n_;
    uint32_t b = 1;  // walking on from the corner just cut: the fan (0, k, k+1) when convex
    size_t failed = 0;  // corners tried since the last cut
    while (remaining > 3) {
      if (!repeated(b) && !isEar(b)) {
        if (++failed < remaining) {
          b = next_[b];
          continue;
        }
        b = leastBad(b, remaining);  // a whole pass found no ear: degenerate input
      }
      const uint32_t a = prev_[b], c = next_[b];
      triangles.insert(triangles.end(), {a, b, c});
      next_[a] = c;
      prev_[c] = a;
      --remaining;
      failed = 0;
      b = c;
    }
    triangles.insert(triangles.end(), {prev_[b], b, next_[b]});
  }

 private:
  // The next corner at the position of b: a zero-length edge, nothing to keep.
  bool repeated(uint32_t b) const { return distance(q_[b], q_[next_[b]]) <= tolerance_; }

  // How b turns from its neighbours: > 0 left, 0 within the tolerance of the line through
  // them (or of them, where they coincide), < 0 right.
  int turnAt(uint32_t b) const {
    const Point &a = q_[prev_[b]], &c = q_[next_[b]];
    const double t = turn(a, q_[b], c), margin = tolerance_ * distance(a, c);
    return t > margin ? 1 : t < -margin ? -1 : 0;
  }

  // p on the left of the line a -> b, or within the tolerance of it.
  bool leftOrOn(const Point& a, const Point& b, const Point& p) const {
    return turn(a, b, p) >= -tolerance_ * distance(a, b);
  }
  bool strictlyLeft(const Point& a, const Point& b, const Point& p) const {
    return turn(a, b, p) > tolerance_ * distance(a, b);
  }

  // b turns left, and no remaining corner that does not is in its triangle or on its boundary
  // (a corner that turns left cannot be in it unless one that does not is: testing those is
  // enough).
  bool isEar(uint32_t b) const {
    if (turnAt(b) <= 0) return false;
    const uint32_t a = prev_[b], c = next_[b];
    for (uint32_t j = next_[c]; j != a; j = next_[j])
      if (turnAt(j) <= 0 && leftOrOn(q_[a], q_[b], q_[j]) && leftOrOn(q_[b], q_[c], q_[j]) &&
          leftOrOn(q_[c], q_[a], q_[j]))
        return false;
    return true;
  }

  // The corner to cut when none is an ear, looking from `from` round the `remaining`: one
  // that does not turn (its triangle has no area, the polygon's area stays), else a left turn
  // with other corners on its triangle's boundary only, else any left turn, else `from`.
  uint32_t leastBad(uint32_t from, size_t remaining) const {
    uint32_t j = from;
    for (size_t k = 0; k < remaining; ++k, j = next_[j])
      if (turnAt(j) == 0) return j;
    uint32_t firstLeft = from;
    bool anyLeft = false;
    j = from;
    for (size_t k = 0; k < remaining; ++k, j = next_[j]) {
      if (turnAt(j) <= 0) continue;
      if (!anyLeft) firstLeft = j;
      anyLeft = true;
      const uint32_t a = prev_[j], c = next_[j];
      bool clear = true;
      for (uint32_t o = next_[c]; clear && o != a; o = next_[o])
        clear = !(strictlyLeft(q_[a], q_[j], q_[o]) && strictlyLeft(q_[j], q_[c], q_[o]) &&
                  strictlyLeft(q_[c], q_[a], q_[o]));
      if (clear) return j;
    }
    return firstLeft;
  }

  const Point* q_;
  uint32_t* prev_;
  uint32_t* next_;
  size_t n_;
  double tolerance_;
};

}  // namespace

void triangulatePolygon(std::span<const vec3> corners, std::vector<uint32_t>& triangles) {
  const size_t n = corners.size();
  if (n < 3) return;
  if (n == 3) {
    triangles.insert(triangles.end(), {0u, 1u, 2u});
    return;
  }

  // Newell's normal, relative to the first corner (less cancellation far from the origin); for
  // a quad that sum is the cross product of its diagonals.
  const glm::dvec3 origin(corners[0]);
  glm::dvec3 normal(0.0);
  if (n == 4) {
    normal = glm::cross(glm::dvec3(corners[2]) - origin, glm::dvec3(corners[3]) - glm::dvec3(corners[1]));
  } else {
    for (size_t i = 0; i < n; ++i) {
      const glm::dvec3 s = glm::dvec3(corners[i]) - origin;
      const glm::dvec3 t = glm::dvec3(corners[i + 1 == n ? 0 : i + 1]) - origin;
      normal += glm::dvec3((s.y - t.y) * (s.z + t.z), (s.z - t.z) * (s.x + t.x), (s.x - t.x) * (s.y + t.y));
    }
  }
  const glm::dvec3 size = glm::abs(normal);
  const int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
  if (!(size[axis] > 0.0) || !std::isfinite(size[axis])) {  // zero net area, or NaN / infinite
    appendFan(n, triangles);
    return;
  }

  // Drop the axis: (y, z), (z, x) or (x, y), whose area is N's component along it; mirrored
  // (u negated) when that is negative, so that the polygon is counter-clockwise.
  const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
  const double mirror = normal[axis] > 0.0 ? 1.0 : -1.0;
  constexpr size_t kSmall = 32;  // corners kept on the stack: no allocation for the usual face
  std::array<Point, kSmall> qSmall;
  std::vector<Point> qLarge(n > kSmall ? n : 0);
  Point* q = n > kSmall ? qLarge.data() : qSmall.data();
  for (size_t i = 0; i < n; ++i) q[i] = {mirror * double(corners[i][ua]), double(corners[i][va])};

  // Strictly convex: every turn left, and the edge directions go round once (their u
  // components change sign twice; a star polygon turning left throughout goes round more).
  bool convex = true;
  int signChanges = 0, lastSign = 0;
  for (size_t i = 0; i < n && convex; ++i) {
    const Point& a = q[i == 0 ? n - 1 : i - 1];
    const Point& b = q[i];
    const Point& c = q[i + 1 == n ? 0 : i + 1];
    convex = turn(a, b, c) > 0.0;
    const int sign = (c.u > b.u) - (c.u < b.u);
    if (sign != 0) {
      if (lastSign != 0 && sign != lastSign) ++signChanges;
      lastSign = sign;
    }
  }
  if (convex && n == 4) {  // turning left 4 times by less than a half turn each: once round
    appendFan(n, triangles);
    return;
  }
  if (convex) {  // the count above misses the change from the last edge back to the first
    int firstSign = 0;
    for (size_t i = 0; i < n && firstSign == 0; ++i) {
      const Point& b = q[i];
      const Point& c = q[i + 1 == n ? 0 : i + 1];
      firstSign = (c.u > b.u) - (c.u < b.u);
    }
    if (firstSign != lastSign) ++signChanges;
    if (signChanges <= 2) {
      appendFan(n, triangles);
      return;
    }
  }

  // On a line: within 2^-20 of the largest coordinate (8 to 16 float ulps of it: what rounding
  // in whatever made the corners, a rotation say, leaves behind).
  double largest = 0.0;
  for (size_t i = 0; i < n; ++i) largest = std::max(largest, std::max(std::abs(q[i].u), std::abs(q[i].v)));
  std::array<uint32_t, kSmall> prevSmall, nextSmall;
  std::vector<uint32_t> prevLarge(n > kSmall ? n : 0), nextLarge(n > kSmall ? n : 0);
  EarClipper(q, n > kSmall ? prevLarge.data() : prevSmall.data(), n > kSmall ? nextLarge.data() : nextSmall.data(), n,
             0x1p-20 * largest)
      .run(triangles);
}

}  // namespace texel
