parts: []
