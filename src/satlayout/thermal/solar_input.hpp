#pragma once
// The Sun on the faces of the bus in the normal GEO attitude (docs/thermal.md,
// "Solar input"). Body frame B of docs/physics.md §0; in the normal attitude
// (docs/attitude-simulation.md) +Z_B points to nadir (the Earth deck), +X_B
// along the velocity (east) and +Y_B against the orbit normal (south), so the
// north panel is the -Y wall and the anti-Earth face the launcher interface.
// The Sun's distance and declination over the year follow the low-precision
// solar coordinates of the Astronomical Almanac; the orbit is circular and
// equatorial, the Sun a point, the Earth's shadow a cylinder of the Earth's
// angular radius seen from GEO.

#include "satlayout/core/enum_names.hpp"

#include <Eigen/Dense>

namespace satlayout::thermal {

enum class BodyFace { north, south, east, west, earth, anti_earth };
inline constexpr EnumNames<BodyFace, 6> kBodyFaceNames{"body face",
                                                      {{{BodyFace::north, "north"},
                                                        {BodyFace::south, "south"},
                                                        {BodyFace::east, "east"},
                                                        {BodyFace::west, "west"},
                                                        {BodyFace::earth, "earth"},
                                                        {BodyFace::anti_earth, "anti_earth"}}}};
constexpr const auto& enum_names(BodyFace) { return kBodyFaceNames; }

// The outward normal of a face in B: north -Y, south +Y, east +X, west -X,
// earth +Z, anti_earth -Z.
Eigen::Vector3d outward_normal_B(BodyFace face);

// How a face's daily solar input counts for its capacity: the largest flux
// of the day (`peak`, the steady rejection under it: the default) or its
// average over the day (`orbit_average`, for a panel whose thermal mass
// carries it through the day).
enum class SolarInputModel { peak, orbit_average };
inline constexpr EnumNames<SolarInputModel, 2> kSolarInputModelNames{
    "solar input model", {{{SolarInputModel::peak, "peak"}, {SolarInputModel::orbit_average, "orbit_average"}}}};
constexpr const auto& enum_names(SolarInputModel) { return kSolarInputModelNames; }

inline constexpr double kStefanBoltzmann = 5.670374419e-8;  //!< σ [W/m^2/K^4]

struct SolarEnvironment {
  double solar_constant = 1367;  //!< [W/m^2] at 1 AU: 1322 (aphelion) to 1414 (perihelion) over the year
  double obliquity = 23.44 * 0.017453292519943295;  //!< [rad] the Sun's largest declination
  double earth_radius = 6378.137e3;                 //!< [m]
  double orbit_radius = 42164.17e3;                 //!< [m] GEO
  SolarInputModel model = SolarInputModel::peak;
  double earth_infrared = 237;  //!< [W/m^2] the Earth's outgoing infrared at the top of its atmosphere
  double albedo = 0.30;         //!< the Earth's mean albedo (sunlight it reflects)
  double earth_angular_radius() const;  //!< [rad] the Earth's disc seen from the orbit (8.70 deg at GEO)
};

// The view factor from a flat face to the Earth's disc in the normal
// attitude: sin²ρ for the Earth deck (the whole disc on its normal); for a
// face whose normal is perpendicular to nadir (north, south, east, west)
// (1/π)(atan(1/X) − X/H²) with H = orbit radius / Earth radius and
// X = √(H² − 1) (half the disc in view); 0 for the anti-Earth face.
double earth_view_factor(BodyFace face, const SolarEnvironment& env);

// The Sun on day `day` (days from J2000.0, 1 January 2000 12:00): its
// declination [rad] and its flux at the Earth's distance [W/m^2].
struct SunOfDay {
  double declination = 0;
  double flux = 0;
};
SunOfDay sun_of_day(double day, const SolarEnvironment& env);

// The flux on a face over one day of a circular equatorial orbit with the
// Sun at declination `declination` and flux `flux` [W/m^2]: its peak and
// its average over the day, eclipse included (the Earth deck loses its
// midnight peak to the eclipse when |δ| is below the Earth's angular radius).
struct DailyFaceFlux {
  double peak = 0;     //!< [W/m^2]
  double average = 0;  //!< [W/m^2]
};
DailyFaceFlux daily_face_flux(BodyFace face, double declination, double flux, double earth_angular_radius);

// The worst (largest) solar input on a face over the year, by env.model:
// the flux [W/m^2] (before the surface's absorptivity), the day (days from
// J2000.0 in the year 2000) and the Sun's declination and flux that day.
// Days are scanned every 0.01 day: the flux is found within 0.1 W/m^2.
struct WorstSolarInput {
  double flux = 0;
  double day = 0;
  double declination = 0;
  double solar_flux = 0;
};
WorstSolarInput worst_solar_input(BodyFace face, const SolarEnvironment& env);

}  // namespace satlayout::thermal
