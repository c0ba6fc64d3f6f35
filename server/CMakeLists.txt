# The HTTP app (library, so tests run it in-process) and the sketchlift binary.
file(GLOB SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SERVER_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
if(NOT SERVER_SOURCES)
  return()  # nothing to build yet
endif()
add_library(sketchlift_server STATIC ${SERVER_SOURCES})
target_link_libraries(sketchlift_server
  PUBLIC sketchlift_api PkgConfig::HTTPLIB spdlog::spdlog CLI11::CLI11 Threads::Threads)
target_compile_definitions(sketchlift_server PUBLIC
  SKETCHLIFT_OPENAPI_PATH="${PROJECT_SOURCE_DIR}/openapi.yaml")
add_executable(sketchlift main.cpp)
target_link_libraries(sketchlift PRIVATE sketchlift_server)
