parts:
	- {name: a}
