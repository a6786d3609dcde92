#pragma once
// A case folder under the system temporary directory, removed when the test ends, with helpers to
// write the files sampleFront reads.
#include "core/FieldFile.hpp"
#include "core/TimeDirectories.hpp"
#include "particles/ParticleFields.hpp"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace mps::test {

class ScratchCase {
 public:
  explicit ScratchCase(const std::string& name) {
    std::random_device seed;
    root_ = std::filesystem::temp_directory_path() / ("mpsSampling-" + std::to_string(seed()));
    dir_ = root_ / name;
    std::filesystem::create_directories(dir_ / "system");
    std::filesystem::create_directories(dir_ / "constant");
  }
  ~ScratchCase() { std::filesystem::remove_all(root_); }
  ScratchCase(const ScratchCase&) = delete;
  ScratchCase& operator=(const ScratchCase&) = delete;

  const std::filesystem::path& dir() const { return dir_; }

  void write(const std::string& relative, const std::string& text) const {
    std::filesystem::create_directories((dir_ / relative).parent_path());
    std::ofstream(dir_ / relative) << text;
  }

  template <int D>
  void writeTime(const std::string& name, const ParticleSet<D>& particles) const {
    WriteOptions options;
    options.precision = 17;
    options.location = name;
    writeTimeDirectory(dir_, name, particleFields(particles), options, std::nullopt);
  }

 private:
  std::filesystem::path root_;
  std::filesystem::path dir_;
};

}  // namespace mps::test
