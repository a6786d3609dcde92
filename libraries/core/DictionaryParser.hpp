#pragma once
// Builds a Dictionary from OpenFOAM-format text: entries, sub-dictionaries, lists (counted and
// uniform ones too), dimension brackets (skipped), #include and $variables.
#include <filesystem>
#include <string>

#include "core/Dictionary.hpp"

namespace mps {

// Parses `text`, the contents of `file` (the name used in messages; #include is relative to its
// folder), into `target`, which gets the name `file`.
void parseDictionaryText(Dictionary& target, std::string text, const std::string& file);

// Reads `file` and parses it; an error if it cannot be read.
void parseDictionaryFile(Dictionary& target, const std::filesystem::path& file);

}  // namespace mps
