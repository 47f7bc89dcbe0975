? [a, b]
: 1
parts: []
