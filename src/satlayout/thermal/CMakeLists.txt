# Heat (docs/thermal.md): the Sun at GEO on the body faces, radiator
# capacity, the local heat-flux density (exact and smooth), the steady
# lumped network solved by Newton, the thermal model and its check, and
# the reader of the thermal inputs.
satlayout_add_layer(thermal
  SOURCES solar_input.cpp radiator.cpp flux_density.cpp smooth_flux.cpp thermal_network.cpp thermal_model.cpp
          thermal_check.cpp thermal_spec_reader.cpp
  DEPS satlayout_io)
