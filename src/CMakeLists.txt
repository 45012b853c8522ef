# Model core: tyre models, vehicle geometry and kinematics, equilibrium,
# solvers. Pure computation: no files, no printing.
file(GLOB STEADYTURN_MODEL_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/tyre/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/equilibrium/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dynamics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/solver/*.cpp)
add_library(steadyturn_model STATIC ${STEADYTURN_MODEL_SOURCES})
target_include_directories(steadyturn_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(steadyturn_model PUBLIC Eigen3::Eigen)
# Eigen parsed once (STEADYTURN_EIGEN_HEADERS, top-level CMakeLists.txt).
target_precompile_headers(steadyturn_model PRIVATE ${STEADYTURN_EIGEN_HEADERS})
# solver/fit.cpp: derivative-free least squares (no I/O).
target_link_libraries(steadyturn_model PRIVATE NLopt::nlopt)
# Unity files (docs/build-time.md): the light sources compile in batches,
# parsing the headers they share once; each AutoDiff-heavy one (5–100 s of
# CPU) compiles alone, so that -j2 keeps both cores busy. Names in
# anonymous namespaces must differ between the files of a library (a clash
# is a "redefinition" error naming both).
set(STEADYTURN_HEAVY_MODEL_SOURCES
  dynamics/state_derivative.cpp dynamics/linearise.cpp dynamics/modes.cpp dynamics/unknowns_jacobian.cpp
  dynamics/relative_equilibrium.cpp equilibrium/tyre_law_derivatives.cpp equilibrium/residual.cpp
  solver/principal_arc.cpp solver/derived_channels.cpp solver/fit.cpp solver/trim.cpp
  solver/point_steps.cpp solver/fixed_point.cpp solver/point_solver.cpp)
set_source_files_properties(${STEADYTURN_HEAVY_MODEL_SOURCES} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(steadyturn_model PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)

# Input and output: YAML parameter files, CSV, formatting. Depends on the core.
file(GLOB STEADYTURN_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(steadyturn_io STATIC ${STEADYTURN_IO_SOURCES})
target_link_libraries(steadyturn_io PUBLIC steadyturn_model yaml-cpp)
target_compile_definitions(steadyturn_io PUBLIC STEADYTURN_VERSION="${PROJECT_VERSION}")
target_precompile_headers(steadyturn_io PRIVATE ${STEADYTURN_EIGEN_HEADERS} <yaml-cpp/yaml.h>)
# io's 40 sources are light (1–7 s each, a third of it loading headers):
# four unity files of ten.
set_target_properties(steadyturn_io PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 10)

# Command line: a thin layer of subcommands over the two libraries.
file(GLOB STEADYTURN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(steadyturn ${STEADYTURN_CLI_SOURCES})
target_link_libraries(steadyturn PRIVATE steadyturn_io CLI11::CLI11 Threads::Threads)
# CLI11 2.1 is header-only (no precompiled mode): each cli/*.cpp compiled
# its inline code again, ~13 s of CPU a file and a third of this binary's
# build even with its header precompiled (docs/build-time.md). Two unity
# files of seven compile it twice instead of fourteen times. So names in
# the anonymous namespaces of cli/*.cpp must differ from file to file (a
# clash is a "redefinition" error).
set_target_properties(steadyturn PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
set_target_properties(steadyturn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
