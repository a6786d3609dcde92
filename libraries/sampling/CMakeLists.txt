file(GLOB sampling_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mps_library(mpsSampling SOURCES ${sampling_sources} LIBS mpsParticles)
