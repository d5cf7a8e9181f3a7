// The contact candidates of one pair (body shape, surface), into out (cleared first), deepest
// first. Candidate 0 is the pair's closest points (exact for separated shapes); the others are
// the further points of a flat-lying shape (GeometryTolerances::flat).
#pragma once

#include "contact/geometry/shapes.hpp"

namespace vh {

// Against a plane: the sphere's lowest point; a capsule's lower end, and its other end when
// the capsule lies flat; a box's up to 4 lowest vertices (MuJoCo's box-plane).
void spherePlane(const Sphere& s, const Plane& p, Contacts& out);
void capsulePlane(const Capsule& c, const Plane& p, const GeometryTolerances& tol, Contacts& out);
void boxPlane(const Box& b, const Plane& p, const GeometryTolerances& tol, Contacts& out);

// Against a fixed box. A sphere or capsule whose centre (segment) is inside the box is pushed
// out through the face of least penetration; a capsule lying flat on a face rests on the two
// ends of its part over that face.
void sphereBox(const Sphere& s, const Box& box, Contacts& out);
void capsuleBox(const Capsule& c, const Box& box, const GeometryTolerances& tol, Contacts& out);

// Body box against surface box: the separating-axis test over the 15 axes gives penetration
// normal and depth; the contact points clip the incident face against the reference face (up
// to 4 points), or lie on the two crossing edges. Separated boxes: their exact closest points.
void boxBox(const Box& body, const Box& surface, const GeometryTolerances& tol, Contacts& out);

}  // namespace vh
