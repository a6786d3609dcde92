file(GLOB vtk_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mps_library(mpsVtk SOURCES ${vtk_sources} LIBS mpsParticles mpsCore VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
# VTK's headers are not ours to keep warning-free under -Werror.
get_target_property(mps_vtk_includes VTK::CommonCore INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(mpsVtk SYSTEM PUBLIC ${mps_vtk_includes})
