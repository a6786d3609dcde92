// Outflow through whole runs on the CPU (OutflowCheck.hpp).
#include "OutflowCheck.hpp"

TEST_CASE("water falling out of a wall-less domain flows out, and a restart carries the outflow particles",
          "[validation][outflow]") {
  mps::test::checkFallingBlockFlowsOut(mps::test::cpuBackend<2>(), "outflow");
}

TEST_CASE("the dam break's run-up over a low far wall flows out beyond it, the rest stays in the tank",
          "[validation][outflow]") {
  mps::test::checkRunUpFlowsOverLowWall(mps::test::cpuBackend<2>(), "outflowOverWall");
}
