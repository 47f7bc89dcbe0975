# yaml-language-server: $schema=../../schemas/layout.schema.json
# Study L's communication satellite (SPEC §3.5): detail layout of floors 2 and
# 3 with Table 8's primary layout and Table 7's rules (distances of Tables 13
# and 14). Launch mode (tanks full).
#
# Assumptions (not in the study; change them to your design):
# - body frame: origin at the launcher-interface centre, +Z along the long axis;
#   +Y north, -Y south (solar-array walls), as SPEC §0 says;
# - usable floor 1680 x 1380 mm (the 1700 x 1400 mm bus minus 10 mm walls);
#   floor 2 at z = 900 mm, floor 3 at z = 2300 mm, plate thickness neglected,
#   parts stand on the top faces;
# - the central cylinder (radius 400 mm) passes through both floors: a keep-out;
# - ACMW4 (the 45-deg skewed wheel) is placed upright: its footprint is the
#   r 174 mm circle;
# - PWC near PLR and PLT within 800 mm (no value in the study);
# - fixed masses: structure 250 kg as a uniform box 1700 x 1400 x 2800 mm centred
#   at z = 1400 mm; oxidiser 970 kg + 30 kg tank at z = 700 mm and fuel
#   525 kg + 25 kg tank at z = 1700 mm (point masses on the axis, 749 L each);
#   pressurant tanks PRP1-2 (8 + 13 kg, cylinders r 197, h 752 mm) on floor 1
#   at (+-550, 0) mm, z = 376 mm.
description: "study L comsat, floors 2 and 3 (launch mode)"
domains:
  - face: floor2
    z: 900 mm
    side: above
    outline: {shape: rectangle, size: [1680 mm, 1380 mm]}
    keep_outs: [{shape: circle, radius: 400 mm, note: central cylinder}]
  - face: floor3
    z: 2300 mm
    side: above
    outline: {shape: rectangle, size: [1680 mm, 1380 mm]}
    keep_outs: [{shape: circle, radius: 400 mm, note: central cylinder}]
components:
  - {name: PLR, shape: box, size: [602 mm, 151 mm, 1005 mm], mass: 16 kg, face: floor2, rotation: steps90}
  - {name: PLT, shape: box, size: [579.5 mm, 104 mm, 1335 mm], mass: 32 kg, face: floor2, rotation: steps90}
  - {name: PWB1, shape: box, size: [231 mm, 179 mm, 469 mm], mass: 30 kg, face: floor2, rotation: steps90}
  - {name: PWB2, shape: box, size: [231 mm, 179 mm, 469 mm], mass: 30 kg, face: floor2, rotation: steps90}
  - {name: PWC, shape: box, size: [469 mm, 244 mm, 469 mm], mass: 30.5 kg, face: floor2, rotation: steps90}
  - {name: ACGR1, shape: box, size: [230 mm, 179 mm, 149 mm], mass: 5 kg, face: floor2, rotation: steps90}
  - {name: ACMW4, shape: cylinder, radius: 174 mm, height: 350 mm, mass: 7.5 kg, face: floor2}
  - {name: OBDH, shape: box, size: [180 mm, 169 mm, 260 mm], mass: 17.5 kg, face: floor3, rotation: steps90}
  - {name: TCRT, shape: box, size: [281 mm, 179 mm, 185 mm], mass: 1.45 kg, face: floor3, rotation: steps90}
  - {name: TCRR, shape: box, size: [281 mm, 179 mm, 275 mm], mass: 1.45 kg, face: floor3, rotation: steps90}
  - {name: TCI, shape: box, size: [160 mm, 49 mm, 33 mm], mass: 0.5 kg, face: floor3, rotation: steps90}
  - {name: ACGR2, shape: box, size: [230 mm, 179 mm, 149 mm], mass: 5 kg, face: floor3, rotation: steps90}
  - {name: ACMW1, shape: cylinder, radius: 173 mm, height: 125 mm, mass: 8.75 kg, face: floor3}
  - {name: ACMW2, shape: cylinder, radius: 173 mm, height: 125 mm, mass: 8.75 kg, face: floor3}
  - {name: ACMW3, shape: cylinder, radius: 173 mm, height: 125 mm, mass: 8.75 kg, face: floor3}
fixed_parts:
  - {name: structure, shape: box, size: [1.7, 1.4, 2.8], mass: 250, position: [0, 0, 1.4]}
  - {name: PRO, shape: point, mass: 1000, position: [0, 0, 0.7]}
  - {name: PRF, shape: point, mass: 550, position: [0, 0, 1.7]}
  - {name: PRP1, shape: cylinder, radius: 0.197, height: 0.752, mass: 21, position: [0.55, 0, 0.376]}
  - {name: PRP2, shape: cylinder, radius: 0.197, height: 0.752, mass: 21, position: [-0.55, 0, 0.376]}
constraints:
  com: {expected: [0, 0], tolerance: [3 mm, 3 mm]}
  far:
    - {a: PLR, b: PLT, distance: 1203.95 mm}
    - {a: TCRT, b: TCRR, distance: 932.87 mm}
  near:
    - {a: TCRT, b: TCI, distance: 261.2 mm}
    - {a: TCRT, b: OBDH, distance: 522.59 mm}
    - {a: TCRR, b: OBDH, distance: 522.59 mm}
    - {a: PWC, b: PLR, distance: 800 mm}
    - {a: PWC, b: PLT, distance: 800 mm}
  near_wall:
    - {part: PLT, wall: +y, distance: 150.5 mm}
    - {part: PLR, wall: -y, distance: 150.5 mm}
    - {part: PWB1, wall: +y, distance: 200.3 mm}
    - {part: PWB2, wall: -y, distance: 200.3 mm}
objective: products
optimizer:
  seed: 1
  circle_accuracy: 5 mm
  iterations: 1000
  patience: 150
