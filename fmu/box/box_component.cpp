// The unit of Box.so (FMI 2.0 and 3.0): the box's instance behind the shared glue.
#include "fmu/box/box_instance.hpp"

namespace vh::fmu {

std::string componentToken() {
  return box::interfaceGuid();
}

Component* instantiateComponent(const std::string& name, const std::string&, Logger logger,
                                bool logging_on, const Dialect& dialect) {
  return new box::BoxInstance(name, std::move(logger), logging_on, dialect);
}

}  // namespace vh::fmu
