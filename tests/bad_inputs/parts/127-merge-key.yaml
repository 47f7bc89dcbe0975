base: &b {mass: 1}
parts: [{<<: *b, name: a}]
