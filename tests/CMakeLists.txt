find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer; tests sit beside the layer they test.
function(pinball_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pinball_rl GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PINBALL_TABLES_DIR="${PROJECT_SOURCE_DIR}/tables"
    PINBALL_BINARY="$<TARGET_FILE:pinball>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

pinball_test(core_test core/rng_test.cpp core/stats_test.cpp)
set(physics_tests physics/toi_test.cpp physics/world_test.cpp physics/property_test.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/physics/table_loader_test.cpp)
  list(APPEND physics_tests physics/table_loader_test.cpp)
endif()
pinball_test(physics_test ${physics_tests})
pinball_test(game_test game/game_test.cpp game/scores_test.cpp)
target_link_libraries(game_test PRIVATE pinball_scores)
pinball_test(rl_test rl/environment_test.cpp)
pinball_test(app_test app/cli_test.cpp)
add_dependencies(app_test pinball)
