// Outflow (Containment.hpp) through a whole run: a block of water with no walls falls out of the
// domain (the particles' bounding box grown by its own size). Every particle must flow out, not be
// lost or diagnosed: the run reaches endTime, says so in the log's count, and writes them as outflow
// particles (kind 3) at rest below where they started; a restart from such a time folder carries
// them along untouched.
#include "CaseRun.hpp"
#include "core/TimeDirectories.hpp"
#include "particles/ParticleFields.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace mps;

TEST_CASE("water falling out of a wall-less domain flows out, and a restart carries the outflow particles",
          "[validation][outflow]") {
  const auto dir = test::scratchCopy("damBreak2D", "outflow");
  std::ofstream(dir / "system" / "blockParticlesDict") << "FoamFile { class dictionary; object blockParticlesDict; }\n"
                                                          "dimension 2;\nspacing 0.01;\n"
                                                          "regions { water { type fluid; min (0 0); max (0.1 0.1); } }\n";
  test::setEntries(dir / "system" / "controlDict", {{"endTime", "0.5"}, {"writeInterval", "0.1"}});
  const RunSummary run = test::runOnCpu<2>(dir);
  CHECK(run.endTime == Approx(0.5));
  CHECK(run.outflow == 100);

  const ParticleSet<2> last = readParticles<2>(dir / listTimes(dir).back().name);
  REQUIRE(last.size() == 100);
  CHECK(last.count(ParticleKind::outflow) == 100);
  for (std::size_t i = 0; i < last.size(); ++i) {
    INFO("particle " << last.id[i]);
    CHECK(last.position[i][1] < 0.0);
    CHECK(norm(last.velocity[i]) == 0.0);
    CHECK(last.pressure[i] == 0.0);
  }

  test::setEntries(dir / "system" / "controlDict", {{"endTime", "0.6"}});
  std::ostringstream log;
  const RunSummary restarted = runSimulation<2>(dir, test::cpuBackend<2>(), log);
  CHECK(restarted.endTime == Approx(0.6));
  CHECK(restarted.outflow == 0);
  CHECK_THAT(log.str(), Catch::Contains("outflow 100"));  // the start's particle count names them
  const ParticleSet<2> after = readParticles<2>(dir / listTimes(dir).back().name);
  CHECK(after.kind == last.kind);
  for (std::size_t i = 0; i < after.size(); ++i) {
    CHECK(after.position[i][0] == last.position[i][0]);
    CHECK(after.position[i][1] == last.position[i][1]);
  }
}
