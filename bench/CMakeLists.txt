find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sketchlift_api benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    SKETCHLIFT_SHARED_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    SKETCHLIFT_BINARY_DIR="${PROJECT_BINARY_DIR}")
endforeach()
