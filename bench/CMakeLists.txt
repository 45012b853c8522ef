# steadyturn_bench: the handling map of the default bike (docs/map.md), timed
# with each solution method and thread count, and the tyre laws of each family
# (tyre_bench.cpp). Added by the top-level
# CMakeLists.txt only when Google Benchmark is found.
add_executable(steadyturn_bench map_bench.cpp tyre_bench.cpp)
target_link_libraries(steadyturn_bench PRIVATE steadyturn_io benchmark::benchmark Threads::Threads)
target_compile_definitions(steadyturn_bench PRIVATE STEADYTURN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(steadyturn_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# steadyturn_stability_bench: the per-point cost of `map --stability`
# (docs/stability.md).
add_executable(steadyturn_stability_bench stability_bench.cpp)
target_link_libraries(steadyturn_stability_bench PRIVATE steadyturn_io benchmark::benchmark Threads::Threads)
target_compile_definitions(steadyturn_stability_bench PRIVATE STEADYTURN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(steadyturn_stability_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# steadyturn_significant_digits_check: io::to_chars_significant against
# std::to_chars(general) on 10⁸ doubles, and both timed (docs/map.md). A plain
# program, not a Google Benchmark: it checks as much as it times.
add_executable(steadyturn_significant_digits_check significant_digits_check.cpp)
target_link_libraries(steadyturn_significant_digits_check PRIVATE steadyturn_io)
target_include_directories(steadyturn_significant_digits_check PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(steadyturn_significant_digits_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
