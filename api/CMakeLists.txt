# Wire formats <-> core types: JSON, SVG, OBJ, glTF; validation and limits.
sketchlift_glob_sources(API_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(sketchlift_api STATIC ${API_SOURCES})
target_link_libraries(sketchlift_api
  PUBLIC sketchlift_core nlohmann_json::nlohmann_json
  PRIVATE TinyGLTF::TinyGLTF pugixml::pugixml)
