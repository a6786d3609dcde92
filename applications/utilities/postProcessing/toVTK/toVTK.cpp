// toVTK: the particles of each time folder as VTK PolyData files for ParaView (VTK/<case>_<index>.vtp
// and the time index VTK/<case>.vtp.series).
#include "core/CommandLine.hpp"
#include "vtk/ToVtkTool.hpp"

int main(int argc, char** argv) {
  return mps::runTool(argc, argv, "toVTK", "Writes the particles of each time folder as VTK .vtp files",
                      mps::declareToVtkOptions, mps::runToVtk);
}
