# The observer runner: a second, text-level interpreter of observer templates
# (support/observer_runner.hpp), used only by the mtl2ta tests and benchmarks
# to check observers against the reference evaluator. Not part of the product.
add_library(gotiga_test_observer_runner STATIC ${CMAKE_CURRENT_SOURCE_DIR}/observer_runner.cpp)
target_include_directories(gotiga_test_observer_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gotiga_test_observer_runner PUBLIC gotiga::mtl2ta gotiga::models PRIVATE gotiga_warnings)
add_library(gotiga::test_observer_runner ALIAS gotiga_test_observer_runner)
