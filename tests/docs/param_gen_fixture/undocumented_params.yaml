# Input of docs.param_gen_refuses_an_undocumented_field: `gain` has no doc, which tacsim_param_gen
# refuses (file:line, the struct and the key) instead of writing a header with an empty Visit doc.
namespace: fixture
doc: "undocumented parameters"
structs:
  - name: UndocumentedParams
    fields:
      - key: rate_hz
        type: double
        default: 20.0
        doc: "publish rate [Hz]"
      - key: gain
        type: double
        default: 1.0
