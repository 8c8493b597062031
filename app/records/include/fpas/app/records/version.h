#pragma once
// Which fpas wrote a file: the project version and `git describe` of the tree it was built from.

#include <string>

namespace fpas::app::records {

/// "0.1.0 (git 8af1a59-dirty)", or "0.1.0" when built outside a git checkout.
std::string FpasVersion();

}  // namespace fpas::app::records
