# yaml-language-server: $schema=../../schemas/layout.schema.json
# Teng et al. 2010 layout benchmark, container R = 500 mm
# Teng et al. 2010 via study L (SPEC §3.4): a cylindrical module with one bearing
# plate at mid-height (zero thickness, z = 0); 18 solid cylinders, h = R/2,
# m = r^2/1000 kg with r in mm, R = 500 mm being the benchmark's container radius
# (the part sizes stay those of R = 500 mm in every variant).
#   large: r = (sqrt(2) - 1) R = 207.106781 mm, m = 42.893219 kg
#   small: r = (3 - 2 sqrt(2)) R = 85.786438 mm, m = 7.359313 kg
# Objective Ix + Iy + Iz about the system CoM; CoM error <= 3 mm; inertia angles
# <= 0.03 rad.
description: "Teng et al. 2010 layout benchmark, container R = 500 mm"
domains:
  - face: top
    z: 0
    side: above
    outline: {shape: circle, radius: 0.5, center: [0, 0]}
  - face: bottom
    z: 0
    side: below
    outline: {shape: circle, radius: 0.5, center: [0, 0]}
components:
  - {name: C1, shape: cylinder, radius: 0.20710678118654757, height: 0.25, mass: 42.893218813452499, face: top}
  - {name: C2, shape: cylinder, radius: 0.20710678118654757, height: 0.25, mass: 42.893218813452499, face: top}
  - {name: C3, shape: cylinder, radius: 0.20710678118654757, height: 0.25, mass: 42.893218813452499, face: top}
  - {name: C4, shape: cylinder, radius: 0.20710678118654757, height: 0.25, mass: 42.893218813452499, face: top}
  - {name: C5, shape: cylinder, radius: 0.085786437626904855, height: 0.25, mass: 7.3593128807148371, face: top}
  - {name: C6, shape: cylinder, radius: 0.085786437626904855, height: 0.25, mass: 7.3593128807148371, face: top}
  - {name: C7, shape: cylinder, radius: 0.085786437626904855, height: 0.25, mass: 7.3593128807148371, face: top}
  - {name: C8, shape: cylinder, radius: 0.085786437626904855, height: 0.25, mass: 7.3593128807148371, face: top}
  - {name: C9, shape: cylinder, radius: 0.085786437626904855, height: 0.25, mass: 7.3593128807148371, face: top}
  - {name: C10, shape: cylinder, radius: 0.20710678118654757, height: 0.25, mass: 42.893218813452499, face: bottom}
  - {name: C11, shape: cylinder, radius: 0.20710678118654757, height: 0.25, mass: 42.893218813452499, face: bottom}
  - {name: C12, shape: cylinder, radius: 0.20710678118654757, height: 0.25, mass: 42.893218813452499, face: bottom}
  - {name: C13, shape: cylinder, radius: 0.20710678118654757, height: 0.25, mass: 42.893218813452499, face: bottom}
  - {name: C14, shape: cylinder, radius: 0.085786437626904855, height: 0.25, mass: 7.3593128807148371, face: bottom}
  - {name: C15, shape: cylinder, radius: 0.085786437626904855, height: 0.25, mass: 7.3593128807148371, face: bottom}
  - {name: C16, shape: cylinder, radius: 0.085786437626904855, height: 0.25, mass: 7.3593128807148371, face: bottom}
  - {name: C17, shape: cylinder, radius: 0.085786437626904855, height: 0.25, mass: 7.3593128807148371, face: bottom}
  - {name: C18, shape: cylinder, radius: 0.085786437626904855, height: 0.25, mass: 7.3593128807148371, face: bottom}
constraints:
  com: {expected: [0, 0], tolerance: [3 mm, 3 mm]}
  inertia_angle: {max: 0.03 rad}
objective: moments
optimizer:
  seed: 1
  tolerance: 1 um
