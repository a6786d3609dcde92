// Still water in a tank (tutorials/hydrostatic2D, H = 0.3 m, l0 = 0.01 m): after 0.5 s the mean
// pressure of the bottom fluid row must be within 2 % of rho g (H - y) (the tolerance); the
// pressure noise (rms deviation from hydrostatic over the fluid below the surface layers) and the
// drift of the free surface are reported and bounded.
#include "CaseRun.hpp"
#include "core/TimeDirectories.hpp"
#include "particles/ParticleFields.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace mps;

TEST_CASE("the hydrostatic tank holds rho g H at the bottom within 2 percent after 0.5 s", "[validation]") {
  const auto dir = test::scratchCopy("hydrostatic2D", "hydrostatic");
  test::setEntries(dir / "system" / "controlDict", {{"endTime", "0.5"}, {"writeInterval", "0.5"}});
  const RunSummary run = test::runOnCpu<2>(dir);
  REQUIRE(run.endTime == Approx(0.5));
  const ParticleSet<2> ps = readParticles<2>(listTimes(dir).back().path);
  const double rho = 1000.0, g = 9.81, H = 0.3, l0 = 0.01;
  double bottomSum = 0.0, expectedSum = 0.0, noise = 0.0, top = 0.0;
  int bottom = 0, interior = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!isFluid(ps.kind[i])) continue;
    const double y = ps.position[i][1];
    top = std::max(top, y);
    if (y < 1.0 * l0) {
      bottomSum += ps.pressure[i];
      expectedSum += rho * g * (H - y);
      ++bottom;
    }
    if (y < H - 3 * l0) {
      noise += std::pow(ps.pressure[i] - rho * g * (H - y), 2);
      ++interior;
    }
  }
  REQUIRE(bottom >= 25);
  const double error = bottomSum / expectedSum - 1.0;
  noise = std::sqrt(noise / interior) / (rho * g * H);
  std::cout << "hydrostatic2D after 0.5 s: bottom pressure error " << 100 * error << " %, pressure noise "
            << 100 * noise << " % of rho g H, top particle at " << top << " m (" << run.steps << " steps, "
            << run.wallSeconds << " s)\n";
  CHECK(std::fabs(error) < 0.02);
  CHECK(noise < 0.05);                      // rms noise under 5 % of the bottom pressure
  CHECK(std::fabs(top - (H - 0.5 * l0)) < 2 * l0);  // the surface stays within two spacings
}
