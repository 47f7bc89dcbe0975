# yaml-language-server: $schema=../../schemas/thermal.schema.json
# A small thermal model (docs/thermal.md): the north and south radiators of
# a GEO bus with heat pipes, one floor joined to both, four units. Read by
# the tests (tests/thermal/thermal_spec_reader_test.cpp); no command reads
# it yet: the bus design file will take the same block as its `thermal` key.
space_temperature: 3 K
sun: {solar_constant: 1367 W/m^2, model: peak}
earth: {infrared: 237 W/m^2, albedo: 0.30}
cavity: true
radiators:
  - name: north
    face: north
    size: [2.0 m, 1.5 m]
    area: 2.8 m^2                     # OSRs on 2.8 of the 3.0 m^2
    surface: {emissivity: 0.80, absorptivity_bol: 0.08, absorptivity_eol: 0.22}
    max_temperature: 45 degC
    spreading: heat_pipes
    spreading_radius: 150 mm
    max_flux_density: 2500 W/m^2
  - name: south
    face: south
    size: [2.0 m, 1.5 m]
    surface: {emissivity: 0.80, absorptivity_bol: 0.08, absorptivity_eol: 0.22}
    max_temperature: 45 degC
    spreading: none
    cells: [4, 3]
    in_plane_conductance: 0.17 W/K    # two 0.5 mm aluminium face sheets
plates:
  - {name: floor1, area: 3.0 m^2, inner_emissivity: 0.85}
joints:
  - {between: [floor1, north], conductance: 1.5 W/K}
  - {between: [floor1, south], conductance: 1.5 W/K}
units:
  - name: TWTA1
    mount: north
    position: [-0.4 m, 0.2 m]
    footprint: [350 mm, 200 mm]
    interface_conductance: 6 W/K
    dissipation: {nominal: 120 W, safe: 15 W}
    operating_temperature: {min: -10 degC, max: 55 degC}
  - name: TWTA2
    mount: north
    position: [0.4 m, 0.2 m]
    footprint: [350 mm, 200 mm]
    rotation_deg: 90
    interface_conductance: 6 W/K
    dissipation: {nominal: 120 W, safe: 15 W}
    operating_temperature: {min: -10 degC, max: 55 degC}
  - name: PCU
    mount: south
    position: [0, 0]
    footprint: [400 mm, 300 mm]
    interface_conductance: 8 W/K
    dissipation: {nominal: 90 W, safe: 60 W, launch: 40 W}
    operating_temperature: {min: -20 degC, max: 50 degC}
  - name: OBC
    mount: floor1
    interface_conductance: 1 W/K
    emissivity: 0.85
    radiating_area: 0.3 m^2
    dissipation: {nominal: 35 W, safe: 35 W}
    operating_temperature: {min: -20 degC, max: 50 degC}
cases:
  - {name: hot, dissipation: max, life: eol, sun: worst}
  - {name: cold, dissipation: min, life: bol, sun: none}
  - {name: safe-mode, dissipation: safe, life: eol, sun: worst}
