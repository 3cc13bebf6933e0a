find_package(GTest REQUIRED)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
include(GoogleTest)

# One test executable per module folder in tests/ (globbed), plus cli/ end-to-end.
function(gotiga_test_suite dir)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target test_${dir})
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest_main gotiga_warnings)
  target_compile_definitions(${target} PRIVATE
    GOTIGA_SHARED_DIR="${GOTIGA_SHARED_DIR}"
    GOTIGA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GOTIGA_BINARY="$<TARGET_FILE:gotiga>")
  # A hung test fails after 15 minutes. The pipeline shards need about 100 s
  # on an idle 2-core machine, and over 300 s when other jobs share it.
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

gotiga_test_suite(models LIBS gotiga::models gotiga::importers)
gotiga_test_suite(zones LIBS gotiga::zones)
gotiga_test_suite(importers LIBS gotiga::importers gotiga::exporters gotiga::models PkgConfig::LIBXML2)
gotiga_test_suite(exporters LIBS gotiga::exporters gotiga::importers gotiga::models PkgConfig::LIBXML2)
gotiga_test_suite(golog LIBS gotiga::golog gotiga::importers gotiga::exporters gotiga::models)
gotiga_test_suite(mtl2ta LIBS gotiga::test_observer_runner gotiga::mtl2ta gotiga::synthesis gotiga::golog gotiga::solver gotiga::models)
gotiga_test_suite(solver LIBS gotiga::solver gotiga::report gotiga::importers gotiga::exporters gotiga::models PkgConfig::LIBXML2)
gotiga_test_suite(synthesis LIBS gotiga::synthesis gotiga::solver gotiga::mtl2ta gotiga::models)
gotiga_test_suite(report LIBS gotiga::report gotiga::synthesis gotiga::solver gotiga::models)
gotiga_test_suite(cli LIBS gotiga::cli gotiga::solver gotiga::mtl2ta gotiga::models pugixml::pugixml)
# Every command shown in the docs, run as shown (tests/docs/).
gotiga_test_suite(docs)
# The solver's own passed list (solver/src/semantics/subsumption_store.hpp) is tested directly.
target_include_directories(test_solver PRIVATE ${CMAKE_SOURCE_DIR}/solver/src)
