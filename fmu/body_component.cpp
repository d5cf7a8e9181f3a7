// The unit of VirtualHuman.so (FMI 2.0 and 3.0): the body's instance behind the shared glue.
#include "fmu/core/component.hpp"
#include "fmu/instance.hpp"

namespace vh::fmu {

std::string componentToken() {
  return interfaceGuid();
}

Component* instantiateComponent(const std::string& name, const std::string& resource_directory,
                                Logger logger, bool logging_on, const Dialect& dialect) {
  return new Instance(name, resource_directory, std::move(logger), logging_on, dialect);
}

}  // namespace vh::fmu
