file(GLOB cpu_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mps_library(mpsCpu SOURCES ${cpu_sources} LIBS mpsMethod OpenMP::OpenMP_CXX)
target_link_libraries(mpsCpu PUBLIC Eigen3::Eigen)
