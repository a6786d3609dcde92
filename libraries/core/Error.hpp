#pragma once
// The one exception type of the project. Libraries throw it with the context a user needs (file,
// line, entry, allowed values); each tool's main() catches it, prints it once, and exits non-zero.
#include <stdexcept>
#include <string>

namespace mps {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Where something was read: "file:line:column" (line/column 0 = unknown, not printed).
struct SourcePosition {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;
};

}  // namespace mps
