~: 1
parts: []
