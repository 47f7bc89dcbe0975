description: x
