// Bad values in system/mpsSchemes, system/mpsSolution, constant/transportProperties and constant/g
// are clear errors before any work starts: the message names the file, line, entry and the allowed
// values or range.
#include "mps/MethodSettings.hpp"

#include <catch2/catch.hpp>

#include <sstream>

using namespace mps;

namespace {

const char* gravity2D = "dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);";
const char* solution = "p { solver PCG; preconditioner diagonal; tolerance 1e-8; maxIter 100; }";

MethodSettings settingsFrom(const std::string& schemes, const std::string& sol = solution,
                            const std::string& transport = "rho 1000; nu 1e-6;", const std::string& g = gravity2D,
                            std::ostream* log = nullptr) {
  std::ostringstream sink;
  return methodSettingsFrom(Dictionary::parse(schemes, "system/mpsSchemes"), Dictionary::parse(sol, "system/mpsSolution"),
                            Dictionary::parse(transport, "constant/transportProperties"),
                            Dictionary::parse(g, "constant/g"), 0.01, 2, log ? *log : sink);
}

}  // namespace

TEST_CASE("an empty mpsSchemes gives the documented defaults", "[settings]") {
  const MethodSettings s = settingsFrom("");
  CHECK(s.kernel == KernelType::rational);
  CHECK(s.numberDensityRadius == 2.1);
  CHECK(s.laplacianRadius == 3.1);
  CHECK(s.gradient == GradientModel::corrected);
  CHECK(s.laplacian == LaplacianModel::standard);
  CHECK(s.source == SourceModel::mixed);
  CHECK(s.mixedWeight == 0.1);
  CHECK(s.hydrostaticDummies);
  CHECK(s.collision == CollisionModel::Lee2011);
  CHECK(s.voidDryWalls);
  CHECK(s.dryMargin == 0.5);
  CHECK(s.repulsionStart == 1.415);
  CHECK(s.repulsionEnd == 1.45);
  CHECK(s.compressibility == CompressibilityModel::diagonal);
  CHECK(s.compressibilityCoefficient == 1e-11);
  CHECK(s.beta == 0.97);
  CHECK(s.spacing == 0.01);
  CHECK(s.g[1] == -9.81);
  CHECK(s.linearSolver.maxIter == 100);
}

TEST_CASE("the repulsion's end before its start is an error naming the entry", "[settings]") {
  CHECK_THROWS_WITH(settingsFrom("repulsion { start 1.5; end 1.42; }"), Catch::Contains("end") && Catch::Contains("start"));
  const MethodSettings s = settingsFrom("repulsion { start 2.1; } wallsAboveSurface keep;");
  CHECK(s.repulsionEnd == 2.1);  // end follows a start beyond its default
  CHECK_FALSE(s.voidDryWalls);
}

TEST_CASE("an unknown model name is an error listing the allowed names", "[settings]") {
  CHECK_THROWS_WITH(settingsFrom("gradient CMSP;"),
                    Catch::Contains("system/mpsSchemes:1:10") && Catch::Contains("gradient") &&
                        Catch::Contains("'CMSP' is not one of: standard CMPS antisymmetric corrected"));
  CHECK_THROWS_WITH(settingsFrom("kernel gauss;"), Catch::Contains("rational") && Catch::Contains("gaussian"));
  CHECK_THROWS_WITH(settingsFrom("", "p { solver GMRES; }"),
                    Catch::Contains("system/mpsSolution") && Catch::Contains("PCG BiCGStab"));
}

TEST_CASE("radii, beta, relaxation and viscosity out of range are errors naming the entry and the range",
          "[settings]") {
  CHECK_THROWS_WITH(settingsFrom("laplacianRadius 0.5;"),
                    Catch::Contains("system/mpsSchemes:1") && Catch::Contains("laplacianRadius") && Catch::Contains(">= 1"));
  CHECK_THROWS_WITH(settingsFrom("freeSurface { beta 1.2; }"),
                    Catch::Contains("beta") && Catch::Contains("(0, 1]"));
  CHECK_THROWS_WITH(settingsFrom("relaxation 0;"), Catch::Contains("relaxation") && Catch::Contains("(0, 1]"));
  CHECK_THROWS_WITH(settingsFrom("", solution, "rho 1000; nu -1e-6;"),
                    Catch::Contains("constant/transportProperties:1") && Catch::Contains("nu") && Catch::Contains(">= 0"));
  CHECK_THROWS_WITH(settingsFrom("", "p { tolerance 2; }"), Catch::Contains("tolerance") && Catch::Contains("(0, 1)"));
  CHECK_THROWS_WITH(settingsFrom("", "p { maxIter 10.5; }"), Catch::Contains("maxIter") && Catch::Contains("whole number"));
  CHECK_THROWS_WITH(settingsFrom("", "p { solver BiCGStab; preconditioner DIC; }"), Catch::Contains("DIC goes with PCG"));
}

TEST_CASE("a 2D case refuses a gravity with a z component and a missing p dictionary", "[settings]") {
  CHECK_THROWS_WITH(settingsFrom("", solution, "rho 1000;", "value (0 -9.81 1);"),
                    Catch::Contains("constant/g") && Catch::Contains("zero z component"));
  CHECK_THROWS_WITH(settingsFrom("", "q { }"), Catch::Contains("system/mpsSolution") && Catch::Contains("p"));
}

TEST_CASE("an unknown entry in mpsSchemes is warned about by name", "[settings]") {
  std::ostringstream log;
  settingsFrom("gradiant CMPS;", solution, "rho 1000;", gravity2D, &log);
  CHECK_THAT(log.str(), Catch::Contains("gradiant") && Catch::Contains("system/mpsSchemes:1"));
}

TEST_CASE("the compressible source defaults to water's compressibility, the diagonal to a regulariser", "[settings]") {
  CHECK(settingsFrom("compressibility compressible;").compressibilityCoefficient == 0.45e-9);
  CHECK(settingsFrom("compressibility diagonal;").compressibilityCoefficient == 1e-11);
  CHECK(settingsFrom("compressibility compressible; compressibilityCoefficient 2e-10;").compressibilityCoefficient ==
        2e-10);
}
