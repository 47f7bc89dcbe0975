# yaml-language-server: $schema=../../schemas/layout.schema.json
# A small layout example (used by the CLI tests): four boxes and a wheel on a
# rectangular deck with the central-cylinder hole as a keep-out, a fixed
# bracket, and a tank below; products objective with a CoM box and one near
# and one far rule.
description: "small deck, 5 components"
domains:
  - face: deck
    z: 0.9
    side: above
    outline: {shape: rectangle, size: [1200 mm, 1000 mm]}
    keep_outs:
      - {shape: circle, radius: 250 mm, center: [0, 0], note: central cylinder}
components:
  - {name: BAT1, shape: box, size: [231 mm, 179 mm, 469 mm], mass: 30 kg, face: deck, rotation: steps90}
  - {name: BAT2, shape: box, size: [231 mm, 179 mm, 469 mm], mass: 30 kg, face: deck, rotation: steps90}
  - {name: PCU, shape: box, size: [469 mm, 244 mm, 200 mm], mass: 30.5 kg, face: deck, rotation: free}
  - {name: OBC, shape: box, size: [180 mm, 169 mm, 260 mm], mass: 17.5 kg, face: deck, rotation: free}
  - {name: RW1, shape: cylinder, radius: 173 mm, height: 125 mm, mass: 8.75 kg, face: deck}
  - {name: BRK, shape: box, size: [100 mm, 100 mm, 50 mm], mass: 2 kg, face: deck, fixed: true, position: [450 mm, -380 mm]}
fixed_parts:
  - {name: tank, shape: cylinder, radius: 0.4, height: 1.0, mass: 300, position: [0, 0, 0.3]}
constraints:
  com: {expected: [0, 0], tolerance: [5 mm, 5 mm]}
  near: [{a: PCU, b: BAT1, distance: 450 mm}]
  far: [{a: BAT1, b: BAT2, distance: 600 mm}]
objective: products
optimizer:
  seed: 1
  iterations: 200
  patience: 40
  colour: red
  circle_accuracy: 10 mm
