# expected error: 3:18: wall.friction: must be >= 0, got -0.2
name: negative_friction
wall: {friction: -0.2}
