# sketchlift_glob_sources(VAR DIR): every .cpp below DIR, re-globbed when files appear.
function(sketchlift_glob_sources var dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${dir}/*.cpp")
  set(${var} ${srcs} PARENT_SCOPE)
endfunction()

# sketchlift_add_tests(DIR LIBS...): one GoogleTest executable per DIR/*_test.cpp, so a
# developer builds and runs only the test they work on (e.g. `ninja stable_matching_test`).
# A test may take 600 s, and three times that when instrumented (SKETCHLIFT_SANITIZE).
function(sketchlift_add_tests dir)
  set(timeout 600)
  if(SKETCHLIFT_SANITIZE)
    set(timeout 1800)
  endif()
  file(GLOB_RECURSE tests CONFIGURE_DEPENDS "${dir}/*_test.cpp")
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name} PRIVATE
      SKETCHLIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SKETCHLIFT_SHARED_DATA="${PROJECT_SOURCE_DIR}/tests/data"
      SKETCHLIFT_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout})
  endforeach()
endfunction()
