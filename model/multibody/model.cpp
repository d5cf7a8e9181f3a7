#include "multibody/model.hpp"

#include "multibody/model_error.hpp"

namespace vh {

int Model::frameId(const std::string& name) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == name) return static_cast<int>(i);
  throw ModelError("model '" + source + "' has no frame named '" + name + "'");
}

int Model::bodyId(const std::string& name) const {
  for (std::size_t i = 0; i < body_names.size(); ++i)
    if (body_names[i] == name) return static_cast<int>(i);
  throw ModelError("model '" + source + "' has no body named '" + name + "'");
}

Eigen::VectorXd Model::neutralConfiguration() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  q[6] = 1.0;  // quaternion w
  return q;
}

}  // namespace vh
