file(GLOB particles_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mps_library(mpsParticles SOURCES ${particles_sources} LIBS mpsCore)
