# expected error: 3:14: malformed YAML: illegal map value
name: malformed_map
wall: yaw_deg: 5
