find_package(GTest REQUIRED)
include(GoogleTest)
sketchlift_add_tests(${CMAKE_CURRENT_SOURCE_DIR}/core sketchlift_core)
sketchlift_add_tests(${CMAKE_CURRENT_SOURCE_DIR}/api sketchlift_api)
if(TARGET sketchlift_server)
  sketchlift_add_tests(${CMAKE_CURRENT_SOURCE_DIR}/server sketchlift_server)
  add_subdirectory(fuzz)
endif()

# The spec lints clean, and real responses of the running server match it.
find_program(NODE_PROGRAM node)
set(REDOCLY ${PROJECT_SOURCE_DIR}/tools/node_modules/.bin/redocly)
if(NODE_PROGRAM AND EXISTS ${REDOCLY})
  add_test(NAME openapi_lint
    COMMAND ${REDOCLY} lint ${PROJECT_SOURCE_DIR}/openapi.yaml --config ${PROJECT_SOURCE_DIR}/redocly.yaml)
  if(TARGET sketchlift)
    add_test(NAME openapi_contract
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/contract/openapi_contract_test.sh
              $<TARGET_FILE:sketchlift> ${PROJECT_SOURCE_DIR})
  endif()
else()
  message(WARNING "node or tools/node_modules missing: OpenAPI lint and contract tests skipped")
endif()

# A clone of the repository without the sibling shared/ folder builds and passes the tests that
# read real inputs (tests/data). Runs alone: it builds while other tests would run.
find_program(GIT_PROGRAM git)
if(GIT_PROGRAM AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME standalone_clone
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/contract/standalone_clone_test.sh
            ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(standalone_clone PROPERTIES RUN_SERIAL TRUE TIMEOUT 1800)
endif()

# Every manifest in docker/k8s/ is valid against the Kubernetes schemas.
if(NODE_PROGRAM AND EXISTS ${PROJECT_SOURCE_DIR}/tools/node_modules/kubernetes-models)
  add_test(NAME k8s_manifests
    COMMAND ${NODE_PROGRAM} ${PROJECT_SOURCE_DIR}/tools/validate-k8s.mjs ${PROJECT_SOURCE_DIR}/docker/k8s)
else()
  message(WARNING "node or tools/node_modules/kubernetes-models missing: manifest validation skipped")
endif()

# The image's runtime stage without a container engine: docker/runtime-packages.txt installed
# with apt-get and proven complete with ldd, then the binary as user nobody on a read-only
# root answers /livez and solves. Skips (77) without apt or root.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET sketchlift)
  add_test(NAME runtime_image
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/contract/runtime_image_test.py
            $<TARGET_FILE:sketchlift> ${PROJECT_SOURCE_DIR}/docker/runtime-packages.txt)
  set_tests_properties(runtime_image PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endif()

# docker/nginx.conf in front of two real replicas: pipelining, slow clients, rolling restart,
# throughput 1 vs 2 replicas. Serial, so that the throughput it prints means something.
find_program(NGINX_PROGRAM nginx PATHS /usr/sbin /sbin)
find_package(Python3 COMPONENTS Interpreter)
if(NGINX_PROGRAM AND Python3_Interpreter_FOUND AND TARGET sketchlift)
  add_test(NAME nginx_front
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/nginx/nginx_front_test.py
            $<TARGET_FILE:sketchlift> ${PROJECT_SOURCE_DIR} ${NGINX_PROGRAM})
  set_tests_properties(nginx_front PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
else()
  message(WARNING "nginx or python3 missing: the nginx front test is skipped")
endif()
