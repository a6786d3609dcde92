file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mps_test(unitSampling SOURCES ${sources} LIBS mpsSampling LABEL unit)
