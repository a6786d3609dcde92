file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mps_test(unitMps SOURCES ${sources} LIBS mpsMethod LABEL unit)
