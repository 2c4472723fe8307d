# Input of docs.key_docs_once_detects_a_doubled_key: in this schema `rate_hz` is documented twice
# (two doc: entries, of which a YAML reader keeps the last), `gain` twice (a # comment in its
# entry beside its doc) and `offset` not at all; `plain` is fine (the comment above its entry is a
# note on the schema), so is `hidden` (no scenario key, its doc is its comment).
namespace: fixture
doc: "doubled parameters"
structs:
  - name: DoubledSchemaParams
    fields:
      - key: rate_hz
        type: double
        default: 20.0
        doc: "publish rate"
        doc: "publish rate [Hz]"
      - key: gain
        type: double
        default: 1.0
        # proportional gain
        doc: "proportional gain [-]"
      - key: offset
        type: double
        default: 0.0
      # a note on the schema: plain and hidden below are fine
      - key: plain
        type: double
        default: 0.0
        doc: "a value, spread over two lines: not
          a comment # at all [-]"
      - key: hidden
        type: double
        default: 0.0
        visit: false
        doc: "not a scenario key"
