# Project-wide warnings, applied per target with parallax_warnings(<target>). A switch over an
# enum that misses a value is an error, not a warning: the closed sets (techniques, height
# searches, image formats, ...) are enums plus switches, and a new value must reach every one.
function(parallax_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers
                         -Werror=switch)
endfunction()
