#pragma once
// Input of docs.key_docs_once_detects_a_doubled_key: `rate_hz` is documented twice (a `///<` and
// its Visit string) and `gain` twice (`///` lines above it); `plain` and `hidden` are fine (a
// plain comment, and a `///` comment on a field that is not a key).

struct DoubledParams {
  double rate_hz = 20.0;  ///< publish rate
  /// proportional gain
  double gain = 1.0;
  double plain = 0.0;  // a code-level note
  /// not a scenario key
  double hidden = 0.0;

  template <typename A>
  void Serialize(A* a) {
    a->Visit("rate_hz", &rate_hz, "publish rate [Hz]");
    a->Visit("gain", &gain, "proportional gain [-]");
    a->Visit("plain", &plain, "a value [-]");
  }
};
