# Bus configuration design (SPEC §3.1), the primary-layout model (§3.2), the
# detail-layout spec of all floors and the two conditions (§3.5).
satlayout_add_layer(bus
  SOURCES bus_spec.cpp bus_spec_reader.cpp modal_estimate.cpp configuration_design.cpp floor_assignment.cpp
          bus_layout.cpp bus_conditions.cpp
  DEPS satlayout_layout)
