# Input of docs.param_gen_refuses_a_doubled_enum_value: the enum names `held` twice, which
# tacsim_param_gen refuses (file:line, the enum and the word) instead of writing a name table
# whose second row could never be parsed.
namespace: fixture
doc: "an enum with a word twice"
enums:
  - name: Pairing
    table: kPairings
    doc: "how samples are paired"
    values:
      - name: held
        doc: "the latest sample"
      - name: held
        doc: "the mean since the previous sample"
structs:
  - name: PairingParams
    fields:
      - key: pairing
        type: std::string
        default: held
        doc: "sample pairing: "
        choices: kPairings
