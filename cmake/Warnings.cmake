# Project-wide warning and sanitizer flags, applied through an interface target
# so that third-party headers and generated code keep their own flags.
add_library(tmsarch_warnings INTERFACE)
target_compile_options(tmsarch_warnings INTERFACE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>)
if(TMSARCH_WERROR)
  target_compile_options(tmsarch_warnings INTERFACE -Werror)
endif()

if(TMSARCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
