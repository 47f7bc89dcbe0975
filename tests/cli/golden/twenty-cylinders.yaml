# Twenty cylinders of two sizes and rising masses on a 0.46 m plate (fill 0.6),
# moments objective: a problem of 20 movable parts, where the search settings
# of larger layouts start (two runs, screened moves, LBFGSpp, the refine stage,
# the swap descent). The layout of tests/cli/golden (LayoutCli.ResultsAreThoseRecorded).
domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: 0.46}}]
components:
  - {name: C1, shape: cylinder, radius: 0.066, height: 0.1, mass: 1, face: f}
  - {name: C2, shape: cylinder, radius: 0.09, height: 0.1, mass: 2, face: f}
  - {name: C3, shape: cylinder, radius: 0.066, height: 0.1, mass: 3, face: f}
  - {name: C4, shape: cylinder, radius: 0.09, height: 0.1, mass: 4, face: f}
  - {name: C5, shape: cylinder, radius: 0.066, height: 0.1, mass: 5, face: f}
  - {name: C6, shape: cylinder, radius: 0.09, height: 0.1, mass: 6, face: f}
  - {name: C7, shape: cylinder, radius: 0.066, height: 0.1, mass: 7, face: f}
  - {name: C8, shape: cylinder, radius: 0.09, height: 0.1, mass: 8, face: f}
  - {name: C9, shape: cylinder, radius: 0.066, height: 0.1, mass: 9, face: f}
  - {name: C10, shape: cylinder, radius: 0.09, height: 0.1, mass: 10, face: f}
  - {name: C11, shape: cylinder, radius: 0.066, height: 0.1, mass: 11, face: f}
  - {name: C12, shape: cylinder, radius: 0.09, height: 0.1, mass: 12, face: f}
  - {name: C13, shape: cylinder, radius: 0.066, height: 0.1, mass: 13, face: f}
  - {name: C14, shape: cylinder, radius: 0.09, height: 0.1, mass: 14, face: f}
  - {name: C15, shape: cylinder, radius: 0.066, height: 0.1, mass: 15, face: f}
  - {name: C16, shape: cylinder, radius: 0.09, height: 0.1, mass: 16, face: f}
  - {name: C17, shape: cylinder, radius: 0.066, height: 0.1, mass: 17, face: f}
  - {name: C18, shape: cylinder, radius: 0.09, height: 0.1, mass: 18, face: f}
  - {name: C19, shape: cylinder, radius: 0.066, height: 0.1, mass: 19, face: f}
  - {name: C20, shape: cylinder, radius: 0.09, height: 0.1, mass: 20, face: f}
constraints:
  com: {tolerance: [0.003, 0.003]}
objective: moments
