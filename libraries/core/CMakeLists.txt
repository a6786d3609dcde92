file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mps_library(mpsCore SOURCES ${core_sources} LIBS Boost::program_options)
# The banner names the build: version and git commit (when built from a checkout).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short HEAD
                OUTPUT_VARIABLE MPS_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT MPS_GIT_COMMIT)
  set(MPS_GIT_COMMIT unknown)
endif()
target_compile_definitions(mpsCore PRIVATE MPS_VERSION="${PROJECT_VERSION}" MPS_GIT_COMMIT="${MPS_GIT_COMMIT}")
