#pragma once
// Study L's published values (SPEC §3.5, Tables 8-15) that the design
// report prints beside the computed ones. Lengths in m, inertias in kg*m^2.

#include <array>

namespace satlayout::bus::study_l {

inline constexpr std::array<double, 3> kNominalMoments{769.909, 271.19, 644.75};   // Table 11
inline constexpr std::array<double, 3> kNominalCom{3.239e-3, 9.860e-3, 1.40397};   // Table 11
inline constexpr std::array<double, 3> kLaunchMoments{1096.179, 1098.65, 344.133};  // Table 12
inline constexpr std::array<double, 3> kLaunchProducts{-0.015, -0.056, -0.173};     // Table 12 (xy, yz, xz)
inline constexpr std::array<double, 3> kLaunchCom{0.607e-3, 1.849e-3, 1.346};       // Table 12
inline constexpr double kComMigrationZ = 57.97e-3;                                  // Tables 11-12
inline constexpr std::array<double, 5> kStability{0.1626, -0.5794, -0.6478, -0.1594, 5.9984};  // Table 15, g7..g11
inline constexpr double kMeanRunSeconds = 1927.76;                                  // Table 9
inline constexpr double kBestRunSeconds = 1296.6;                                   // Table 9
inline constexpr double kSuccessRate = 0.4;                                         // Table 9
inline constexpr std::array<double, 2> kFloorHeights{0.9, 2.3};                     // §3.1
inline constexpr std::array<double, 3> kBusSize{1.7, 1.4, 2.8};                     // §3.1
inline constexpr double kFirstModeHz = 20.4;                                        // §3.1, study L's FE model

}  // namespace satlayout::bus::study_l
