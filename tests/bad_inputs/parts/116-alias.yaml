a: &x [1, 2]
parts: *x
