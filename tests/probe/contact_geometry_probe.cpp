// Runs the contact geometry's narrow phase on pairs read from a file, for the coal oracle test
// (tests/python/test_contact_geometry_oracle.py).
//
//   vh_contact_geometry_probe INPUT OUTPUT
//
// INPUT: raw little-endian doubles, records of 31: the pair (0 sphere-plane, 1 capsule-plane,
// 2 box-plane, 3 sphere-box, 4 capsule-box, 5 box-box), then the body shape and the surface in
// 15 numbers each (unused ones zero):
//   sphere: center (3), radius; capsule: a (3), b (3), radius;
//   box: rotation (3 x 3, row-major), center (3), half extents (3); plane: normal (3), offset.
// OUTPUT: raw doubles, records of 41: the number of candidates, then 4 slots of distance,
// normal (3), on_body (3), on_surface (3) (unused slots zero). Default tolerances.
#include <array>
#include <cstdio>
#include <fstream>

#include "contact/geometry/narrow_phase.hpp"

namespace {

using Record = std::array<double, 15>;

vh::Sphere sphere(const Record& r) {
  return {{r[0], r[1], r[2]}, r[3]};
}
vh::Capsule capsule(const Record& r) {
  return {{r[0], r[1], r[2]}, {r[3], r[4], r[5]}, r[6]};
}
vh::Plane plane(const Record& r) {
  return {{r[0], r[1], r[2]}, r[3]};
}
vh::Box box(const Record& r) {
  vh::Box b;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) b.rotation(i, j) = r[static_cast<std::size_t>(3 * i + j)];
  }
  b.center = {r[9], r[10], r[11]};
  b.half_extents = {r[12], r[13], r[14]};
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s INPUT OUTPUT\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  std::ofstream out(argv[2], std::ios::binary);
  if (!in || !out) {
    std::fprintf(stderr, "cannot open the input or output file\n");
    return 1;
  }
  const vh::GeometryTolerances tol;
  double kind = 0.0;
  Record a{}, s{};
  vh::Contacts contacts;
  while (in.read(reinterpret_cast<char*>(&kind), sizeof kind) &&
         in.read(reinterpret_cast<char*>(a.data()), sizeof a) &&
         in.read(reinterpret_cast<char*>(s.data()), sizeof s)) {
    switch (static_cast<int>(kind)) {
      case 0:
        vh::spherePlane(sphere(a), plane(s), contacts);
        break;
      case 1:
        vh::capsulePlane(capsule(a), plane(s), tol, contacts);
        break;
      case 2:
        vh::boxPlane(box(a), plane(s), tol, contacts);
        break;
      case 3:
        vh::sphereBox(sphere(a), box(s), contacts);
        break;
      case 4:
        vh::capsuleBox(capsule(a), box(s), tol, contacts);
        break;
      case 5:
        vh::boxBox(box(a), box(s), tol, contacts);
        break;
      default:
        std::fprintf(stderr, "unknown pair %g\n", kind);
        return 1;
    }
    std::array<double, 41> record{};
    record[0] = contacts.size();
    for (int k = 0; k < contacts.size(); ++k) {
      const vh::ContactCandidate& c = contacts[k];
      double* slot = record.data() + 1 + 10 * k;
      slot[0] = c.distance;
      for (int i = 0; i < 3; ++i) {
        slot[1 + i] = c.normal[i];
        slot[4 + i] = c.on_body[i];
        slot[7 + i] = c.on_surface[i];
      }
    }
    out.write(reinterpret_cast<const char*>(record.data()), sizeof record);
  }
  return 0;
}
