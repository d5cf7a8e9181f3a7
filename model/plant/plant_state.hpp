// Layout of the plant's state vector y = [q, v, bristle anchors, work integrals].
#pragma once

#include "multibody/model.hpp"

namespace vh {

constexpr int kContactCount = 8;  // 4 sole corners per foot

enum WorkTerm { kActuatorWork = 0, kContactWork, kJointStopWork, kExternalWork, kWorkTermCount };

struct StateLayout {
  explicit StateLayout(const Model& model)
      : nq(model.nq),
        nv(model.nv),
        q(0),
        v(nq),
        anchors(nq + nv),
        work(anchors + 2 * kContactCount),
        size(work + kWorkTermCount) {}
  int nq, nv;
  int q, v, anchors, work, size;  // offsets and total size
};

}  // namespace vh
