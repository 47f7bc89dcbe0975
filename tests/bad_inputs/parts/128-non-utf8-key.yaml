parts: []
kéy: 1
