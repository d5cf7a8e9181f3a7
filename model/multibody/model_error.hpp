// The one exception type of the model layer: a message naming the file, element and value.
#pragma once

#include <stdexcept>
#include <string>

namespace vh {

class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace vh
