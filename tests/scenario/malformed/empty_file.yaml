# expected error: 1:1: name: missing required key 'name'
