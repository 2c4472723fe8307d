# expected error: 4:21: flight_control.attitude_rate_hz: must be > 0, got -500
name: rate_not_positive
flight_control:
  attitude_rate_hz: -500
