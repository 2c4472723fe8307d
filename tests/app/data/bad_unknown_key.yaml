name: unknown_key
sensors:
  trackball: {rate_hx: 20}
