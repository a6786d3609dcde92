// A run restarted from a time folder continues exactly: one run of 20 steps and two runs of 10
// steps (the second starting from the first's last time) write bit-identical fields (binary format).
#include "CaseRun.hpp"
#include "core/TimeDirectories.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

using namespace mps;

namespace {
std::string bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST_CASE("a restart from a time folder continues exactly like the uninterrupted run", "[validation][restart]") {
  const std::map<std::string, std::string> control = {{"writeFormat", "binary"},
                                                      {"adjustTimeStep", "yes"},
                                                      {"writeControl", "timeStep"},
                                                      {"writeInterval", "10"},
                                                      {"deltaT", "1e-3"},
                                                      {"maxDeltaT", "1e-3"}};
  const auto whole = test::scratchCopy("damBreak2D", "restartWhole");
  const auto halves = test::scratchCopy("damBreak2D", "restartHalves");
  for (const auto& dir : {whole, halves}) test::setEntries(dir / "system" / "controlDict", control);
  test::setEntries(whole / "system" / "controlDict", {{"endTime", "0.02"}});
  test::setEntries(halves / "system" / "controlDict", {{"endTime", "0.01"}});
  test::runOnCpu<2>(whole);
  test::runOnCpu<2>(halves);
  test::setEntries(halves / "system" / "controlDict", {{"endTime", "0.02"}, {"startFrom", "latestTime"}});
  std::ostringstream log;
  const BackendFactory<2> cpu = [](const MethodParameters<2>& p, const StepPlan& plan, const LinearSolverSettings& s) {
    return std::unique_ptr<Backend<2>>(new cpu::CpuBackend<2>(p, plan, s));
  };
  runSimulation<2>(halves, cpu, log);
  const auto a = listTimes(whole), b = listTimes(halves);
  REQUIRE(a.size() == 3);  // 0, 0.01, 0.02
  REQUIRE(b.size() == 3);
  REQUIRE(a.back().name == b.back().name);
  for (const char* field : {"positions", "U", "p"}) {
    INFO("field " << field);
    CHECK(bytes(a.back().path / field) == bytes(b.back().path / field));
  }
  // and the run really moved the fluid between the two halves
  CHECK(bytes(b[1].path / "positions") != bytes(b[2].path / "positions"));
}
