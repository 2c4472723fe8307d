file(GLOB _s *.cc)
add_library(globbed ${_s})
