#pragma once
// A case folder under the system temporary directory, removed when the test ends.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

namespace mps::test {

class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& caseName) {
    std::random_device seed;
    root_ = std::filesystem::temp_directory_path() / ("mpsVtk-" + std::to_string(seed()));
    dir_ = root_ / caseName;
    std::filesystem::create_directories(dir_);
  }
  ~ScratchFolder() { std::filesystem::remove_all(root_); }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path root_;
  std::filesystem::path dir_;
};

inline std::string fileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace mps::test
