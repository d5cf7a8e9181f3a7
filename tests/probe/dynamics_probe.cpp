// Evaluates the dynamics algorithms at states read from a file, for the Pinocchio oracle test
// (tests/python/test_pinocchio_oracle.py).
//
//   vh_dynamics_probe URDF INPUT OUTPUT
//
// INPUT: raw little-endian doubles, records of [q (nq), v (nv), a (nv), tau (nv)].
// OUTPUT: one text line "nq nv nframes name1 name2 ...\n", then raw doubles, per record:
//   M (nv x nv, row-major), nle (nv), g (nv), rnea(q, v, a) (nv), aba(q, v, tau) (nv),
//   com (3), vcom (3), Jcom (3 x nv, row-major), kinetic energy, potential energy, and per frame:
//   position (3), rotation (3 x 3, row-major), Jacobian LOCAL_WORLD_ALIGNED (6 x nv, row-major).
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <vector>

#include "dynamics/aba.hpp"
#include "dynamics/center_of_mass.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/jacobians.hpp"
#include "dynamics/rnea.hpp"
#include "multibody/urdf_loader.hpp"

namespace {

void writeRowMajor(std::ofstream& out, const Eigen::MatrixXd& m) {
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
  out.write(reinterpret_cast<const char*>(r.data()),
            static_cast<std::streamsize>(r.size() * sizeof(double)));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s URDF INPUT OUTPUT\n", argv[0]);
    return 2;
  }
  try {
    const vh::Model model = vh::loadUrdfModel(argv[1]);
    vh::Data data(model);
    const char* frame_names[] = {"lhand",    "rhand",    "lfoot_c1", "lfoot_c2", "lfoot_c3",
                                 "lfoot_c4", "rfoot_c1", "rfoot_c2", "rfoot_c3", "rfoot_c4"};
    std::vector<int> frames;
    for (const char* name : frame_names) frames.push_back(model.frameId(name));

    std::ifstream in(argv[2], std::ios::binary);
    std::ofstream out(argv[3], std::ios::binary);
    if (!in || !out) throw std::runtime_error("cannot open the input or output file");
    out << model.nq << ' ' << model.nv << ' ' << frames.size();
    for (const char* name : frame_names) out << ' ' << name;
    out << '\n';

    const int record = model.nq + 3 * model.nv;
    Eigen::VectorXd buffer(record);
    vh::Matrix6x J(6, model.nv);
    while (in.read(reinterpret_cast<char*>(buffer.data()), record * sizeof(double))) {
      const Eigen::VectorXd q = buffer.head(model.nq);
      const Eigen::VectorXd v = buffer.segment(model.nq, model.nv);
      const Eigen::VectorXd a = buffer.segment(model.nq + model.nv, model.nv);
      const Eigen::VectorXd tau = buffer.tail(model.nv);
      writeRowMajor(out, vh::crba(model, data, q));
      writeRowMajor(out, vh::nonLinearEffects(model, data, q, v));
      writeRowMajor(out, vh::computeGeneralizedGravity(model, data, q));
      writeRowMajor(out, vh::rnea(model, data, q, v, a));
      writeRowMajor(out, vh::aba(model, data, q, v, tau));
      vh::centerOfMass(model, data, q, v);
      writeRowMajor(out, data.com);
      writeRowMajor(out, data.vcom);
      vh::jacobianCenterOfMass(model, data, q);
      writeRowMajor(out, data.Jcom);
      Eigen::Vector2d energies(vh::kineticEnergy(model, data, q, v),
                               vh::potentialEnergy(model, data, q));
      writeRowMajor(out, energies);
      vh::computeJointJacobians(model, data, q);
      vh::updateFramePlacements(model, data);
      for (int f : frames) {
        writeRowMajor(out, data.oMf[f].p);
        writeRowMajor(out, data.oMf[f].R);
        vh::frameJacobian(model, data, f, J);
        writeRowMajor(out, J);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vh_dynamics_probe: %s\n", e.what());
    return 1;
  }
}
