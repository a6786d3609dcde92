#pragma once
// A fresh folder under the system temp directory for one test, deleted afterwards; optionally a case
// folder of that name inside it (tools that name their output after the case need the name).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

namespace mps::test {

class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& caseName = "") {
    std::random_device seed;
    root_ = std::filesystem::temp_directory_path() /
            ("mpsFoamTest-" + std::to_string(seed()) + std::to_string(seed()));
    path_ = caseName.empty() ? root_ : root_ / caseName;
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path root_;
  std::filesystem::path path_;
};

inline void writeText(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace mps::test
