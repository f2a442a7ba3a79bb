# Warnings live on an INTERFACE target that every hexswarm target links PRIVATE.
add_library(hexswarm_warnings INTERFACE)
add_library(hexswarm::warnings ALIAS hexswarm_warnings)
target_compile_options(hexswarm_warnings INTERFACE
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU,Clang>>:-Wall -Wextra -Wpedantic
    -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast
    -Woverloaded-virtual>
  $<$<AND:$<COMPILE_LANGUAGE:C>,$<C_COMPILER_ID:GNU,Clang>>:-Wall -Wextra>)
