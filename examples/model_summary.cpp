// Prints the virtual human's summary: mass, degrees of freedom, CoM height standing.
#include <cstdio>
#include <exception>

#include "dynamics/center_of_mass.hpp"
#include "dynamics/kinematics.hpp"
#include "multibody/urdf_loader.hpp"

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : VH_DEFAULT_URDF;
  try {
    const vh::Model model = vh::loadUrdfModel(path);
    vh::Data data(model);
    Eigen::VectorXd q = model.neutralConfiguration();
    // Stand the zero posture on the ground: the lowest sole corner at z = 0.
    vh::forwardKinematics(model, data, q);
    vh::updateFramePlacements(model, data);
    double lowest = 0.0;
    for (std::size_t k = 0; k < model.frames.size(); ++k)
      if (model.frames[k].name.find("foot_c") != std::string::npos)
        lowest = std::min(lowest, data.oMf[k].p.z());
    q[2] = -lowest;
    const vh::Vector3 com = vh::centerOfMass(model, data, q);
    std::printf("model          %s\n", path);
    std::printf("mass           %.3f kg\n", model.total_mass);
    std::printf("bodies         %d (root + %d revolute joints)\n", model.nbodies,
                model.nbodies - 1);
    std::printf("nq / nv        %d / %d (free flyer 7 / 6, joints %d)\n", model.nq, model.nv,
                model.nActuated());
    std::printf("frames         %zu\n", model.frames.size());
    std::printf("pelvis height  %.4f m (soles on the ground)\n", q[2]);
    std::printf("CoM            (%.4f, %.4f, %.4f) m, height %.4f m\n", com.x(), com.y(), com.z(),
                com.z());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
