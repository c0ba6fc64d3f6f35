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

# tests/server/cli_test runs the binary: make it build first (tests/ is added after server/).
function(sketchlift_cli_test_depends_on_binary)
  if(TARGET cli_test)
    add_dependencies(cli_test sketchlift)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL sketchlift_cli_test_depends_on_binary)
