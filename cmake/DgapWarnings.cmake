# Warning set shared by every project target (MuJoCo's set plus a few).
add_library(dgap_warnings INTERFACE)
target_compile_options(dgap_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wimplicit-fallthrough -Wvla -Wnon-virtual-dtor)
