# One test binary; every test file below tests/ is compiled in, so a test
# cannot be written and left unregistered.
file(GLOB_RECURSE STEADYTURN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(steadyturn_tests ${STEADYTURN_TEST_SOURCES})
target_link_libraries(steadyturn_tests PRIVATE steadyturn_io GTest::gtest_main GTest::gmock Threads::Threads)
target_include_directories(steadyturn_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(steadyturn_tests PRIVATE
  STEADYTURN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STEADYTURN_BINARY="$<TARGET_FILE:steadyturn>"
  STEADYTURN_PYTHON="/usr/bin/python3")
add_dependencies(steadyturn_tests steadyturn)
# GoogleTest's and Eigen's headers, parsed once for the ~60 test files.
target_precompile_headers(steadyturn_tests PRIVATE <gtest/gtest.h> ${STEADYTURN_EIGEN_HEADERS})
include(GoogleTest)
gtest_discover_tests(steadyturn_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
