#pragma once
// Error types. Bad user input (files, fields, values, CLI arguments) throws InputError with a
// message naming what was wrong; the CLI turns it into exit code 2. Internal invariants abort.

#include <stdexcept>
#include <string>

namespace fpas {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace fpas
