add_library(lib listed.cc)
