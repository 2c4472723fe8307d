tacsim_add_test(NAME scenario_unit_tests
  SOURCES
    yaml_read_archive_test.cc
    scenario_read_test.cc
    scenario_validate_test.cc
    scenario_overrides_test.cc
    scenario_write_test.cc
    scenario_reference_test.cc
    malformed_corpus_test.cc
    fuzz_findings_test.cc
    hardware_mirror_test.cc
    envelope_test.cc
    sweep_test.cc
    named_values_test.cc
    bag_mapping_file_test.cc
  LIBS tacsim_scenario tacsim_faults tacsim_sensors
  LABELS unit)
