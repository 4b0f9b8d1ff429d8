#pragma once
// The one error type of glyphscan. It is thrown at the boundaries (files, fonts, PNG, user-supplied values)
// and carries a one-line message that names the file or the value at fault; hot paths never throw.
#include <stdexcept>
#include <string>

namespace glyphscan {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace glyphscan
