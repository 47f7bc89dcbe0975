# yaml-language-server: $schema=../../schemas/harness.schema.json
# A connection list (docs/harness.md). Read by the tests
# (tests/harness/harness_reader_test.cpp); no command reads it yet: the bus
# design file will take the same block as its `harness` key.
routing_factor: 1.3
connections:
  - {from: PCU, to: TWTA1, type: power, linear_mass: 0.12 kg/m}
  - {from: PCU, to: TWTA2, type: power, linear_mass: 0.12 kg/m}
  - {from: OBC, to: PCU, type: data, lines: 4, line_mass: 9 g/m}
  - {from: OBC, to: TWTA1, type: data, lines: 2, line_mass: 9 g/m, note: "telemetry and commands"}
