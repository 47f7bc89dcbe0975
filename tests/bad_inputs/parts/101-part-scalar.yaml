parts: [5]
