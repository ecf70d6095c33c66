# The sanitizer build (./run sanitize, docs/reliability.md "Sanitizers and fuzzing"):
# PARALLAX_SANITIZE=ON instruments every target with AddressSanitizer (LeakSanitizer included)
# and UndefinedBehaviorSanitizer, plus float-divide-by-zero, which clang's -fsanitize=undefined
# leaves out (float-cast-overflow is in it, and named for the reader). Every check aborts, so
# undefined behaviour fails the test that reached it instead of printing a line nobody reads.
# It needs clang: the same build carries libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link), so the fuzz targets (tests/fuzz) link against this very library.
option(PARALLAX_SANITIZE "Build with ASan + UBSan and libFuzzer coverage (clang only)" OFF)

if(PARALLAX_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PARALLAX_SANITIZE needs clang (libFuzzer); configure with "
                        "-DCMAKE_CXX_COMPILER=clang++, as ./run sanitize does")
  endif()
  set(parallax_sanitizers address,undefined,float-cast-overflow,float-divide-by-zero)
  add_compile_options(-fsanitize=${parallax_sanitizers},fuzzer-no-link
                      -fno-sanitize-recover=undefined,float-cast-overflow,float-divide-by-zero
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${parallax_sanitizers})

  # Keeps Mesa's driver loaded until exit (the file says why); a machine without it has nothing
  # of Mesa's to report either, so a missing driver only skips this.
  find_file(PARALLAX_MESA_DRIVER swrast_dri.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri
            NO_DEFAULT_PATH)
  if(PARALLAX_MESA_DRIVER)
    add_library(parallax_keep_mesa_driver OBJECT
                ${PROJECT_SOURCE_DIR}/tests/sanitize/keep_mesa_driver_loaded.cpp)
    target_compile_definitions(parallax_keep_mesa_driver PRIVATE
                               PARALLAX_MESA_DRIVER="${PARALLAX_MESA_DRIVER}")
    link_libraries(parallax_keep_mesa_driver ${CMAKE_DL_LIBS})
  endif()
endif()
