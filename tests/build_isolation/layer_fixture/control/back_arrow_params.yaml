# a parameter schema whose generated header would include a higher layer (control -> sim)
namespace: fixture
doc: "back-arrow parameters"
includes:
  - core/named_values.h
  - sim/world.h
structs: []
