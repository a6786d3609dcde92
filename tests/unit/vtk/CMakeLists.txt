file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mps_test(unitVtk SOURCES ${sources} LIBS mpsVtk LABEL unit)
