# a parameter schema the folder's CMakeLists.txt does not name (build_isolation.sources_listed_by_name)
namespace: fixture
doc: "forgotten parameters"
structs: []
