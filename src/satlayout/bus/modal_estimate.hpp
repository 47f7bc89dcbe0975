#pragma once
// Analytic first-mode estimate of the bus on the launcher (SPEC §3.1): the
// central cylinder as a thin-walled beam clamped at the separation plane,
// carrying point masses (floors with their units, tanks, ...) and its own
// distributed mass. Rayleigh's quotient with the static deflection under a
// uniform 1 g load as the trial shape: ω² = g Σ m u / Σ m u², an upper bound
// of the true first frequency within a few per cent for these mass
// distributions (tests/bus/modal_estimate_test.cpp compares it with the exact
// tip-mass cantilever). Bending only (no shear, no joint flexibility).

#include <vector>

namespace satlayout::bus {

struct LumpedMass {
  double mass = 0;  //!< [kg]
  double z = 0;     //!< [m] above the clamp, 0 <= z <= length
};

struct BeamModel {
  double length = 0;          //!< [m]
  double bending_stiffness = 0;  //!< [N*m^2] E I
  double axial_stiffness = 0;    //!< [N] E A
  double mass_per_length = 0;    //!< [kg/m] the beam's own, uniform
  std::vector<LumpedMass> masses;
};

struct ModalResult {
  double frequency_hz = 0;
  double required_hz = 0;
  bool satisfied = false;
};

// Thin-walled circular tube: I = π r³ t, A = 2π r t.
BeamModel thin_tube_beam(double length, double radius, double thickness, double young_modulus,
                         double mass_per_length);

double lateral_frequency_hz(const BeamModel& beam);  // first bending mode
double axial_frequency_hz(const BeamModel& beam);    // first longitudinal mode

}  // namespace satlayout::bus
