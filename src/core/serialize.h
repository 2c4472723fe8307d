#pragma once
// Every parameter struct lists its fields once, in a Serialize(Archive*) member (Drake style):
//
//   template <typename Archive>
//   void Serialize(Archive* a) {
//     a->Visit("rate_hz", &rate_hz, "sample rate [Hz]");
//     a->Visit("trackball", &trackball, "trackball model");   // nested struct with Serialize
//   }
//
// The scenario's parameter structs are not written by hand: each section is declared in a schema
// (src/FOLDER/NAME.yaml, one entry per field: key, type, default, doc), from which
// tacsim_param_gen (tools/param_gen) writes the struct and this list at build time
// (cmake/TacsimParams.cmake). The YAML reader (src/scenario) and writer (resolved scenario.yaml),
// the documentation generator and the `--set` overrides all walk the same list, so a field added
// to a schema is readable, written, documented and overridable with no other change. Supported
// field types: bool, int, int64_t, double, std::string, std::array<double, N>,
// std::optional<double>, nested structs with Serialize, std::vector<struct>,
// std::map<std::string, struct>. The doc is the key's one documentation (units, provenance,
// special values; docs.scenario_keys_documented_once).
