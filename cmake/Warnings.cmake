# Project-wide warnings, applied per target with parallax_warnings(<target>).
function(parallax_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
endfunction()
