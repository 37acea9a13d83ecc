include_guard(GLOBAL)
# Compile options for post's own tests, examples and benchmarks (never for users of post::post).
add_library(post_project_options INTERFACE)
target_compile_options(post_project_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion
  # GCC 12 warns on designated initializers that leave members to their defaults, the intended
  # use of post's option structs.
  -Wno-missing-field-initializers
  $<$<BOOL:${POST_WARNINGS_AS_ERRORS}>:-Werror>)
if(POST_SANITIZE)
  target_compile_options(post_project_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(post_project_options INTERFACE -fsanitize=address,undefined)
endif()
