# The solver library: geometry and algorithms on core types. No HTTP, JSON or files.
sketchlift_glob_sources(CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(sketchlift_core STATIC ${CORE_SOURCES})
target_include_directories(sketchlift_core PUBLIC ${PROJECT_SOURCE_DIR})
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
target_link_libraries(sketchlift_core PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL Ceres::ceres
                      PkgConfig::IPOPT PkgConfig::CBC)
