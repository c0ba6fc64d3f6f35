# Fuzz entry points (one per parser that takes user bytes). Every build links each into
# <name>_replay, which replays tests/fuzz/corpus/<name>/ (seeds and every input that once
# crashed) as a ctest. With SKETCHLIFT_FUZZ=ON (clang) the same object also becomes a
# libFuzzer binary fuzz_<name>; tests/fuzz/run_fuzzers.sh runs them for a bounded time.
set(SKETCHLIFT_FUZZ_TARGETS curves_request obj canvas_request pose_request svg gltf multipart http
    pose_json strokes_json skeleton_request)
add_library(fuzz_replay_main OBJECT replay_main.cpp)
foreach(name ${SKETCHLIFT_FUZZ_TARGETS})
  if(name STREQUAL "http")
    set(libs sketchlift_server)
  else()
    set(libs sketchlift_api)
  endif()
  add_library(fuzz_entry_${name} OBJECT ${name}_fuzz.cpp)
  target_include_directories(fuzz_entry_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_entry_${name} PRIVATE ${libs})
  add_executable(${name}_replay $<TARGET_OBJECTS:fuzz_entry_${name}> $<TARGET_OBJECTS:fuzz_replay_main>)
  target_link_libraries(${name}_replay PRIVATE ${libs})
  add_test(NAME fuzz_replay_${name}
    COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 300)
  if(SKETCHLIFT_FUZZ)
    add_executable(fuzz_${name} $<TARGET_OBJECTS:fuzz_entry_${name}>)
    target_link_libraries(fuzz_${name} PRIVATE ${libs})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
