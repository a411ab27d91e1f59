# Google Benchmark programs. Not part of ctest (tests never time anything); run them by hand:
#   build/tests/bench/bench_spatial    build/tests/bench/bench_io    build/tests/bench/bench_transfer    build/tests/bench/bench_rig
#   build/tests/bench/bench_detail
find_package(benchmark 1.7 REQUIRED)
add_executable(bench_spatial bench_spatial.cpp)
target_link_libraries(bench_spatial PRIVATE mien::spatial mien::sample benchmark::benchmark mien_warnings)
add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE mien::io mien::sample benchmark::benchmark mien_warnings)
target_compile_definitions(bench_io PRIVATE MIEN_SHARED_DATA="${MIEN_SHARED_DATA}")
add_executable(bench_transfer bench_transfer.cpp)
target_link_libraries(bench_transfer PRIVATE mien::transfer mien::io mien::sample nlohmann_json::nlohmann_json benchmark::benchmark mien_warnings)
target_compile_definitions(bench_transfer PRIVATE MIEN_SHARED_DATA="${MIEN_SHARED_DATA}")
add_executable(bench_rig bench_rig.cpp)
target_link_libraries(bench_rig PRIVATE mien::rig mien::io mien::sample nlohmann_json::nlohmann_json benchmark::benchmark mien_warnings)
target_include_directories(bench_rig PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_rig PRIVATE MIEN_SHARED_DATA="${MIEN_SHARED_DATA}")
add_executable(bench_detail bench_detail.cpp)
target_link_libraries(bench_detail PRIVATE mien::detail mien::sample benchmark::benchmark mien_warnings)
