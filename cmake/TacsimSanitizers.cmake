# Build-wide sanitizer and fuzzing instrumentation (scripts/sanitize, scripts/fuzz).
# Included before any target is defined: every tacsim library must be instrumented the same way
# (ASan's container checks and libFuzzer's coverage need it), so these are directory-wide
# add_compile_options, not per-target flags. Neither changes floating-point semantics.
option(TACSIM_SANITIZE
  "Build with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize; clang or gcc)" OFF)

set(_tacsim_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # gcc leaves float-cast-overflow out of -fsanitize=undefined (clang includes it); the log and
  # scenario readers convert user numbers to integers, so we want it
  list(APPEND _tacsim_sanitizers -fsanitize=float-cast-overflow)
endif()

if(TACSIM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TACSIM_BUILD_FUZZERS needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz does)")
  endif()
  # libraries get coverage instrumentation; only the fuzz executables link the libFuzzer main
  add_compile_options(${_tacsim_sanitizers} -fsanitize=fuzzer-no-link)
  add_link_options(${_tacsim_sanitizers})
elseif(TACSIM_SANITIZE)
  add_compile_options(${_tacsim_sanitizers})
  add_link_options(${_tacsim_sanitizers})
endif()
