# yaml-language-server: $schema=../../schemas/bus-design.schema.json
# Study L's communication satellite (SPEC §3.1, §3.5) from its launcher and
# equipment list (Table 4): configuration design, primary layout (which
# floor), detail layout of all floors (Table 7's rules), launch and nominal
# conditions. Run: satlayout layout design examples/layout/geo-comsat.yaml
#
# Frame B (SPEC §0): origin at the centre of the launcher-interface
# (separation) plane, +Z along the long axis towards the Earth deck, +Y north,
# -Y south (the solar-array walls), +X east, -X west (the antenna walls).
# Every value the study does not give is ASSUMED and marked so beside it.
description: "study L GEO comsat (Table 4), 3 floors"
reference: study_l                      # print study L's published values (SPEC §3.5) beside the design's
launcher:
  name: "study L's launcher (2600 kg to GTO)"
  capacity: 2600 kg                     # SPEC §3.1
  mass_margin: 0.05                     # ASSUMED: 5 % of the capacity kept as system margin
  first_lateral_min: 10 Hz              # SPEC §3.1
  first_axial_min: 30 Hz                # SPEC §3.1
  fairing:
    usable_diameter: 3030.7 mm          # ASSUMED: the static envelope whose largest square is study L's 2143 mm (2143 * sqrt 2); outer diameter 3.35 m
    cylinder_height: 4100 mm            # SPEC §3.1
    total_height: 6297 mm               # SPEC §3.1 (cone tip)
bus:
  floors: 3                             # SPEC §3.1 (study L: three floors)
  stowed_clearance: [221.5 mm, 371.5 mm] # ASSUMED: per side, stowed dishes on +-X, stowed arrays + hold-downs on +-Y; reproduces study L's 1700 x 1400 mm
  part_clearance: 35 mm                 # ASSUMED: above the tallest unit of a floor (harness bend, brackets)
  height_step: 100 mm                   # ASSUMED: floor heights rounded up to 100 mm (study L's are round: 900, 2300)
  tank_clearance: 20 mm                 # ASSUMED: radial, tank to central-cylinder wall
  tank_gap: 40 mm                       # ASSUMED: between tanks, below the first and above the last (tank skirts)
structure:
  wall_areal_mass: 4.5 kg/m^2           # ASSUMED: aluminium-honeycomb sandwich side walls with inserts
  floor_areal_mass: 6 kg/m^2            # ASSUMED: floors carry the units (thicker skins)
  deck_areal_mass: 6 kg/m^2             # ASSUMED: Earth deck
  cylinder_areal_mass: 12 kg/m^2        # ASSUMED: CFRP central cylinder with its rings
  plate_thickness: 15 mm                # ASSUMED: D_t of eq. 5
  wall_thickness: 10 mm                 # ASSUMED: usable floor 1680 x 1380 mm
  cylinder_thickness: 3 mm              # ASSUMED: smeared wall thickness of the central cylinder
  young_modulus: 70 GPa                 # ASSUMED: quasi-isotropic CFRP laminate
tanks:                                  # stacked on the axis from the bottom, in this order
  - {name: PRO, volume: 749 L, propellant_mass: 970 kg, shell_mass: 30 kg, radius: 490 mm}   # volume, mass SPEC §3.5; shell mass and radius ASSUMED (radius: the stack fits 2800 mm)
  - {name: PRF, volume: 749 L, propellant_mass: 525 kg, shell_mass: 25 kg, radius: 490 mm}   # volume, mass SPEC §3.5; shell mass and radius ASSUMED
equipment:                              # Table 4; masses per unit
  - {name: PLT, subsystem: payload, shape: box, size: [602 mm, 151 mm, 1005 mm], mass: 16 kg}
  - {name: PLT, subsystem: payload, shape: box, size: [579.5 mm, 104 mm, 1335 mm], mass: 32 kg}
  - {name: TCRT, subsystem: ttc, shape: box, size: [281 mm, 179 mm, 185 mm], mass: 1.45 kg}
  - {name: TCRR, subsystem: ttc, shape: box, size: [281 mm, 179 mm, 275 mm], mass: 1.45 kg}
  - {name: TCI, subsystem: ttc, shape: box, size: [160 mm, 49 mm, 33 mm], mass: 0.5 kg}
  - {name: PWB, count: 2, subsystem: power, shape: box, size: [231 mm, 179 mm, 469 mm], mass: 30 kg}
  - {name: PWC, subsystem: power, shape: box, size: [469 mm, 244 mm, 469 mm], mass: 30.5 kg}
  - {name: OBDH, subsystem: obdh, shape: box, size: [180 mm, 169 mm, 260 mm], mass: 17.5 kg}
  - {name: ACGR, count: 2, subsystem: aocs, shape: box, size: [230 mm, 179 mm, 149 mm], mass: 5 kg}
  - {name: ACMW, count: 3, subsystem: aocs, shape: cylinder, radius: 173 mm, height: 125 mm, mass: 8.75 kg}
  - {name: ACMW4, subsystem: aocs, shape: cylinder, radius: 174 mm, height: 350 mm, mass: 7.5 kg,
     note: "the 45-deg skewed wheel, ASSUMED upright in its r 174 mm cylinder"}
  - {name: PRP, count: 2, subsystem: propulsion, shape: cylinder, radius: 197 mm, height: 752 mm, mass: 21 kg,
     note: "pressurant tanks, 8 kg gas + 13 kg tank (Table 4)"}
  # Wall and deck units (not laid out): positions ASSUMED, symmetric where the study is silent.
  - {name: ACSE, count: 2, subsystem: aocs, mount: wall, shape: box, size: [170 mm, 170 mm, 205 mm], mass: 3.5 kg,
     positions: [[300 mm, 0, 2902.5 mm], [-300 mm, 0, 2902.5 mm]], note: "Earth sensors on the Earth deck"}
  - {name: ACSS, count: 12, subsystem: aocs, mount: wall, shape: box, size: [50 mm, 50 mm, 35 mm], mass: 0.01 kg,
     positions: [[867.5 mm, 400 mm, 500 mm], [867.5 mm, -400 mm, 500 mm], [-867.5 mm, 400 mm, 500 mm], [-867.5 mm, -400 mm, 500 mm],
                 [867.5 mm, 400 mm, 1400 mm], [867.5 mm, -400 mm, 1400 mm], [-867.5 mm, 400 mm, 1400 mm], [-867.5 mm, -400 mm, 1400 mm],
                 [867.5 mm, 400 mm, 2300 mm], [867.5 mm, -400 mm, 2300 mm], [-867.5 mm, 400 mm, 2300 mm], [-867.5 mm, -400 mm, 2300 mm]],
     note: "coarse Sun sensors on the east/west walls"}
  - {name: ACFS, count: 4, subsystem: aocs, mount: wall, shape: box, size: [131 mm, 121 mm, 46 mm], mass: 0.35 kg,
     positions: [[600 mm, 500 mm, 2823 mm], [-600 mm, 500 mm, 2823 mm], [600 mm, -500 mm, 2823 mm], [-600 mm, -500 mm, 2823 mm]],
     note: "fine Sun sensors (Table 4's second ACSS1-4, renamed) on the deck corners"}
  - {name: ACST, count: 2, subsystem: aocs, mount: wall, shape: box, size: [159 mm, 171 mm, 289 mm], mass: 3.5 kg,
     positions: [[0, 500 mm, 2944.5 mm], [0, -500 mm, 2944.5 mm]], note: "star trackers on the deck"}
  - {name: ACTR, count: 16, subsystem: aocs, mount: wall, shape: point, mass: 0.5 kg,
     positions: [[850 mm, 650 mm, 50 mm], [800 mm, 700 mm, 50 mm], [-850 mm, 650 mm, 50 mm], [-800 mm, 700 mm, 50 mm],
                 [850 mm, -650 mm, 50 mm], [800 mm, -700 mm, 50 mm], [-850 mm, -650 mm, 50 mm], [-800 mm, -700 mm, 50 mm],
                 [850 mm, 650 mm, 2750 mm], [800 mm, 700 mm, 2750 mm], [-850 mm, 650 mm, 2750 mm], [-800 mm, 700 mm, 2750 mm],
                 [850 mm, -650 mm, 2750 mm], [800 mm, -700 mm, 2750 mm], [-850 mm, -650 mm, 2750 mm], [-800 mm, -700 mm, 2750 mm]],
     note: "thrusters at the bus corners, two per corner, top and bottom"}
other_masses:                           # parts form (docs/input-files.md); both conditions
  - {name: PLA1, shape: cylinder, radius: 634 mm, height: 50 mm, mass: 10 kg, position: [950 mm, 0, 1800 mm],
     rotation: {axis: [0, 1, 0], angle: 90 deg}}   # ASSUMED 10 kg TX dish stowed on the east wall
  - {name: PLA2, shape: cylinder, radius: 502 mm, height: 50 mm, mass: 8 kg, position: [-950 mm, 0, 1800 mm],
     rotation: {axis: [0, 1, 0], angle: 90 deg}}   # ASSUMED 8 kg RX dish stowed on the west wall
  - {name: PLF1, shape: point, mass: 2 kg, position: [400 mm, 200 mm, 2850 mm]}    # ASSUMED feed on the deck
  - {name: PLF2, shape: point, mass: 2 kg, position: [-400 mm, 200 mm, 2850 mm]}   # ASSUMED feed on the deck
  - {name: TCA, shape: point, mass: 0.5 kg, position: [0, -300 mm, 2900 mm]}       # ASSUMED omni antenna on the deck
  - {name: harness-power, shape: box, size: [1600 mm, 1300 mm, 2700 mm], mass: 39.5 kg, position: [0, 0, 1400 mm]}  # Table 4 mass; ASSUMED spread uniformly through the bus
  - {name: harness-data, shape: box, size: [1600 mm, 1300 mm, 1300 mm], mass: 9.5 kg, position: [0, 0, 2000 mm]}    # Table 4 mass; ASSUMED spread over floors 2-3
  - {name: PRL, shape: cylinder, radius: 355 mm, height: 705 mm, mass: 5 kg, position: [0, 0, -200 mm]}  # ASSUMED 5 kg apogee engine, mostly inside the adapter
solar_arrays:
  mass: 39.5 kg                         # Table 4 (both wings)
  stowed: {size: [1600 mm, 100 mm, 2600 mm], offset: 150 mm, z: 1400 mm}   # ASSUMED: folded stack against each +-Y wall
  deployed: {size: [3000 mm, 40 mm, 3400 mm], offset: 2500 mm, z: 1400 mm} # size SPEC §3.5; ASSUMED centre 2500 mm out from each wall (yoke)
primary_layout:
  expected_com_z: 1346 mm               # ASSUMED z_e: study L's launch CoM height (Table 12)
  gamma0: 0.25                          # ASSUMED γ0; γ starts at γ0 + 0.2 and drops by gamma_step on the floor that failed
  gamma_step: 0.05
  retries: 4
  method: milp                          # or pso (study L's method)
  pins:                                 # study L: communication units and OBDH on floor 3, payload and power on floor 2
    - {subsystem: ttc, floor: 3}
    - {subsystem: obdh, floor: 3}
    - {subsystem: payload, floor: 2}
    - {subsystem: power, floor: 2}
    - {subsystem: propulsion, floor: 1}  # ASSUMED rule: pressurant tanks on the base plate beside the engine (Table 8 has them there)
  pso: {generations: 200, population: 40}
detail_layout:                          # Table 7 rules with the distances of Tables 13 and 14
  com_tolerance: [3 mm, 3 mm]           # ASSUMED δx, δy (as examples/layout/study-l-floors.yaml)
  far:
    - {a: PLR, b: PLT, distance: 1203.95 mm}
    - {a: TCRT, b: TCRR, distance: 932.87 mm}
  near:
    - {a: TCRT, b: TCI, distance: 261.2 mm}
    - {a: TCRT, b: OBDH, distance: 522.59 mm}
    - {a: TCRR, b: OBDH, distance: 522.59 mm}
    - {a: PWC, b: PLR, distance: 800 mm}  # ASSUMED: no value in the study
    - {a: PWC, b: PLT, distance: 800 mm}  # ASSUMED: no value in the study
  near_wall:
    - {part: PLT, wall: north, distance: 150.5 mm}
    - {part: PLR, wall: south, distance: 150.5 mm}
    - {part: PWB1, wall: north, distance: 200.3 mm}
    - {part: PWB2, wall: south, distance: 200.3 mm}
  optimizer: {seed: 1, runs: 1, circle_accuracy: 5 mm, iterations: 1000, patience: 150}
