// Layout of the plant's state vector y = [q, v, bristle anchors, work integrals].
#pragma once

#include "multibody/model.hpp"

namespace vh {

constexpr int kSoleContactCount = 8;  // 4 sole corners per foot

// kExternalWork: the interaction wrenches' work, sum of F.v + M.omega at their points (port work).
enum WorkTerm { kActuatorWork = 0, kContactWork, kJointStopWork, kExternalWork, kWorkTermCount };

// One bristle anchor (x, y) per contact point: the sole corners, then the body's spheres.
struct StateLayout {
  StateLayout(const Model& model, int contact_count)
      : nq(model.nq),
        nv(model.nv),
        contacts(contact_count),
        q(0),
        v(nq),
        anchors(nq + nv),
        work(anchors + 2 * contact_count),
        size(work + kWorkTermCount) {}
  int nq, nv, contacts;
  int q, v, anchors, work, size;  // offsets and total size
};

}  // namespace vh
