# bad input: top level is a list, not a mapping
- name: bad
- duration: 1
