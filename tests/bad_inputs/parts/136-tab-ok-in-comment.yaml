#	x
parts: []
