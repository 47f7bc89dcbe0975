parts: []
[31m
