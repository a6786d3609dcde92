file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mps_test(unitCore SOURCES ${sources} LIBS mpsCore LABEL unit)
