# expected error: 4:12: faults[0].type: unknown fault type 'slide'; valid values: slip, tick_loss, sample_drop, encoder_read_failure, contact_loss, sensor_bias, mocap_dropout (did you mean 'slip'?)
name: fault_type
faults:
  - {type: slide, start_s: 10, end_s: 12}
