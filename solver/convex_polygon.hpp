// Convex polygons in the plane, as the support region of the CoM is one: a fixed-capacity vertex
// list, its area, the signed distance of a point to its boundary, and an inward offset (the
// region shrunk by a safety margin).
#pragma once

#include <Eigen/Core>

namespace vh {

// The vertices in counter-clockwise order, no two consecutive ones equal (a vertex may lie on
// the edge between its neighbours). Fewer than three vertices is a
// degenerate polygon: empty (0), a point (1) or a segment (2). The columns beyond size() are
// storage: the capacity is fixed at construction, so that filling the polygon again does not
// allocate.
class ConvexPolygon {
 public:
  explicit ConvexPolygon(int capacity = 0) : vertices_(2, capacity) {}

  int size() const { return size_; }
  int capacity() const { return static_cast<int>(vertices_.cols()); }
  bool empty() const { return size_ == 0; }
  Eigen::Vector2d vertex(int i) const { return vertices_.col(i); }

  void clear() { size_ = 0; }
  // Throws std::length_error when full.
  void push(const Eigen::Vector2d& v);
  void pop() { --size_; }
  void set(int i, const Eigen::Vector2d& v) {
    vertices_.col(i) = v;
  }  // the last vertex; the polygon must not be empty

 private:
  Eigen::Matrix2Xd vertices_;
  int size_ = 0;
};

// The area (shoelace formula; zero for fewer than three vertices).
double polygonArea(const ConvexPolygon& polygon);

// The signed distance of p to the boundary of the polygon: positive inside, negative outside,
// zero on it. A point or a segment has no inside, so this is minus the distance to it; an empty
// polygon gives -infinity.
double signedDistance(const ConvexPolygon& polygon, const Eigen::Vector2d& p);

// The polygon shrunk inward by margin (>= 0): the points of the polygon at least margin from its
// boundary, which is the intersection of the half-planes of its edges each moved inward by margin
// (clipped one after the other, so the result is exact up to rounding). Empty when nothing is
// left (always for a degenerate polygon and margin > 0). scratch is the clipping's other buffer;
// out and scratch need a capacity of twice the polygon's size (each clip adds at most one vertex,
// and every edge of an intermediate polygon lies on an edge or an offset edge). out must not be
// the polygon itself. Throws std::invalid_argument for a negative or NaN margin, or a capacity
// too small.
void shrinkPolygon(const ConvexPolygon& polygon, double margin, ConvexPolygon& out,
                   ConvexPolygon& scratch);

}  // namespace vh
