parts: {a: 1}
