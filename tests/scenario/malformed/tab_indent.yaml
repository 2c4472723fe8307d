# expected error: 3:1: malformed YAML:
name: tab_indent
	seed: 1
