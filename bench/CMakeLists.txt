# Each program links the one module it measures (and what that module links).
add_executable(parallax_bench cpu_render_bench.cpp)
target_link_libraries(parallax_bench PRIVATE parallax_cpu benchmark::benchmark)
parallax_warnings(parallax_bench)

add_executable(parallax_truth_bench truth_bench.cpp)
target_link_libraries(parallax_truth_bench PRIVATE parallax_truth benchmark::benchmark)
parallax_warnings(parallax_truth_bench)

add_executable(parallax_vdm_bake_bench vdm_bake_bench.cpp)
target_link_libraries(parallax_vdm_bake_bench PRIVATE parallax_bake benchmark::benchmark)
parallax_warnings(parallax_vdm_bake_bench)

add_executable(parallax_vdm_compression_sweep vdm_compression_sweep.cpp)
target_link_libraries(parallax_vdm_compression_sweep PRIVATE parallax_bake)
parallax_warnings(parallax_vdm_compression_sweep)

# Truth against the exact bilinear field and its converged self (docs/truth.md, "Accuracy"); the
# independent exact caster lives with the truth tests.
add_executable(parallax_truth_accuracy_sweep truth_accuracy_sweep.cpp)
target_include_directories(parallax_truth_accuracy_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(parallax_truth_accuracy_sweep PRIVATE parallax_truth fmt::fmt)
parallax_warnings(parallax_truth_accuracy_sweep)

add_executable(parallax_distance_bake_bench distance_bake_bench.cpp)
target_link_libraries(parallax_distance_bake_bench PRIVATE parallax_bake benchmark::benchmark)
parallax_warnings(parallax_distance_bake_bench)
