file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mps_test(unitParticles SOURCES ${sources} LIBS mpsParticles LABEL unit)
