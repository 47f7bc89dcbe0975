#pragma once
// Study L's published values (SPEC §3.5, Tables 8-15) that the design
// report prints beside the computed ones when the bus design file names the
// study (`reference: study_l`, BusSpec::reference). Lengths in m unless a
// name says mm, inertias in kg*m^2.

#include <array>
#include <string_view>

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
inline constexpr double kFairingSquareSide = 2.143;                                 // §3.1, largest square section

// Table 8: the floor (1-based) of each unit.
struct FloorOf {
  std::string_view unit;
  int floor;
};
inline constexpr std::array<FloorOf, 17> kTable8{{
    {"PRP1", 1},  {"PRP2", 1},  {"PLR", 2},   {"PLT", 2},  {"PWB1", 2},  {"PWB2", 2},  {"PWC", 2},  {"ACGR1", 2},
    {"ACMW4", 2}, {"OBDH", 3},  {"TCRT", 3},  {"TCRR", 3}, {"TCI", 3},   {"ACGR2", 3}, {"ACMW1", 3}, {"ACMW2", 3},
    {"ACMW3", 3}}};

// Tables 13 and 14 [mm], by the name of satlayout's constraint.
struct Distance {
  std::string_view constraint;
  double mm;
};
inline constexpr std::array<Distance, 9> kTables13And14{{
    {"near TCRT - TCI", 207.13},   {"near TCRT - OBDH", 511.64}, {"near TCRR - OBDH", 515.55},
    {"near wall PLT +y", 105},     {"near wall PLR -y", 105},    {"near wall PWB1 +y", 153.5},
    {"near wall PWB2 -y", 153.5},  {"far PLR - PLT", 1348.28},   {"far TCRT - TCRR", 977.11}}};

// Table 10 (seed 002, text): x, y [mm] and α [deg] of each unit; z is not given.
struct Position {
  std::string_view unit;
  double x_mm, y_mm, angle_deg;
};
inline constexpr std::array<Position, 17> kTable10{{
    {"PLR", 145.886, 595, 180},        {"PLT", 443.712, -617.5, 180},    {"PWB1", -700.208, 550, 90},
    {"PWB2", -334.507, -550, 90},      {"PWC", 59.197, 293.347, 119.590}, {"OBDH", 317.304, -293.741, 23.535},
    {"TCRT", 672.992, -110.962, 157.290}, {"TCRR", -190.298, -568.651, 8.645}, {"TCI", 671.003, 96.161, 97.716},
    {"ACGR1", -552.148, 312.255, 54.208}, {"ACGR2", -560.281, 321.554, 25.073}, {"ACMW4", 605.196, 313.964, 73.629},
    {"ACMW1", 596.371, 489.508, 0},    {"ACMW2", -374.475, 618, 0},      {"ACMW3", -768, 507.153, 0},
    {"PRP1", 600, 450, 0},             {"PRP2", -600, -450, 90}}};

}  // namespace satlayout::bus::study_l
