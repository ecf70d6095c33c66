// The one exception type of the library: its message is a complete, user-facing sentence that
// names the file or flag at fault and what was expected, so the CLI can print it as it is.
#pragma once

#include <stdexcept>
#include <string>

namespace parallax {

class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace parallax
