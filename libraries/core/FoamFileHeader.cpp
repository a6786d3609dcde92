#include "core/FoamFileHeader.hpp"

namespace mps {

namespace {

std::string entryLine(const std::string& keyword, const std::string& value) {
  std::string line = "    " + keyword;
  line.append(keyword.size() < 12 ? 12 - keyword.size() : 1, ' ');
  return line + value + ";\n";
}

}  // namespace

std::string formatFoamFileHeader(const FoamFileHeader& header) {
  std::string text =
      "/*--------------------------------*- C++ -*----------------------------------*\\\n"
      "  mpsFoam\n"
      "\\*---------------------------------------------------------------------------*/\n"
      "FoamFile\n{\n";
  text += entryLine("version", "2.0");
  text += entryLine("format", header.format == WriteFormat::binary ? "binary" : "ascii");
  // The sizes a binary reader needs; written for ASCII too, as OpenFOAM does.
  text += entryLine("arch", "\"LSB;label=64;scalar=64\"");
  text += entryLine("class", header.className);
  if (!header.location.empty()) text += entryLine("location", "\"" + header.location + "\"");
  text += entryLine("object", header.object);
  text +=
      "}\n"
      "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
  return text;
}

}  // namespace mps
