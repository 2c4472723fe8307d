# Warnings for tacsim's own targets only (never global flags, never value-changing FP flags).
function(tacsim_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -fno-fast-math)
  if(TACSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
