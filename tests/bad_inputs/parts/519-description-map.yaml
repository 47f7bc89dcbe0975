# yaml-language-server: $schema=../../schemas/parts.schema.json
# A small GEO bus for the massprops command: every shape kind once.
# Body frame: origin at the centre of the launcher interface, +Z along the
# long axis. Masses are illustrative (study L, Table 4 where given).
description: {a: 1}
parts:
  - {name: structure, shape: hollow_cylinder, mass: 120 kg, position: [0, 0, 1.4 m], radius: 600 mm, inner_radius: 585 mm, height: 2800 mm}
  - {name: floor-2, shape: panel, mass: 25 kg, position: [0, 0, 900 mm], size: [1700 mm, 1400 mm, 20 mm]}
  - {name: oxidiser, shape: cylinder, mass: 970 kg, position: [0, 0, 800 mm], radius: 500 mm, height: 954 mm}
  - {name: PLR, shape: box, mass: 16 kg, position: [350 mm, 500 mm, 1402.5 mm], size: [602 mm, 151 mm, 1005 mm]}
  - {name: PLT, shape: box, mass: 32 kg, position: [-340 mm, -560 mm, 1567.5 mm], size: [579.5 mm, 104 mm, 1335 mm]}
  - {name: PWC, shape: box, mass: 30.5 kg, position: [-400 mm, 300 mm, 1134.5 mm], size: [469 mm, 244 mm, 469 mm], rotation_deg: 90}
  - {name: ACMW4, shape: cylinder, mass: 7.5 kg, position: [500 mm, -250 mm, 1075 mm], radius: 174 mm, height: 350 mm,
     rotation: {axis: [1, 1, 0], angle: 45 deg}}
  - {name: thrusters, shape: point, mass: 8 kg, position: [0, 0, 100 mm]}
  - name: apogee-engine
    shape: given
    mass: 4.5 kg
    position: [0, 0, -200 mm]
    inertia: {xx: 0.2 kg*m^2, yy: 0.2 kg*m^2, zz: 0.28 kg*m^2}
