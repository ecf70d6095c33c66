# The fuzz targets (docs/reliability.md, "Sanitizers and fuzzing"): one libFuzzer program per
# loader, linked against the sanitized, coverage-instrumented library of the PARALLAX_SANITIZE
# build. Each gets a short run in the suite (label fuzz); `./run fuzz SECONDS` runs them longer
# through the same script. What a run finds stays in the build folder: the inputs that reached
# new code in fuzz/<target>/corpus (the next run starts from them), crashes in fuzz/<target>/findings.
set(PARALLAX_FUZZ_SECONDS 15 CACHE STRING "Seconds of each fuzz target's run in the suite")
set(run_target ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh)

# The same list as ./run fuzz's.
foreach(target image scene vdm_file baked_file)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_link_libraries(${target}_fuzz PRIVATE parallax_library)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  parallax_warnings(${target}_fuzz)
  add_test(NAME fuzz.${target}
           COMMAND ${run_target} $<TARGET_FILE:${target}_fuzz>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                   ${CMAKE_CURRENT_BINARY_DIR}/${target} ${PARALLAX_FUZZ_SECONDS})
  math(EXPR timeout "${PARALLAX_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endforeach()
