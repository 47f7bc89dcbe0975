# yaml-language-server: $schema=../../schemas/maneuver.schema.json
# Free tumble (controller: none), the validation case: angular momentum in
# the inertial frame and kinetic energy are conserved. 0.05 s RK4 steps.
name: free-tumble
initial:
  rates: [1 deg/s, -3 deg/s, 1.5 deg/s]
controller: none
integration_step: 0.05 s
sequence:
  - {type: coast, duration: 1000 s, label: "free tumble"}
