{
  "components": [
    {
      "face": "deck",
      "fixed": false,
      "mass": 30.0,
      "name": "BAT1",
      "position": [
        0.1615099664909849,
        -0.3490697075014909,
        1.1345
      ],
      "rotation": "steps90",
      "rotation_deg": 180.0,
      "shape": "box",
      "size": [
        0.231,
        0.179,
        0.46900000000000003
      ]
    },
    {
      "face": "deck",
      "fixed": false,
      "mass": 30.0,
      "name": "BAT2",
      "position": [
        0.1918557730246501,
        0.38936567550348433,
        1.1345
      ],
      "rotation": "steps90",
      "rotation_deg": 0.0,
      "shape": "box",
      "size": [
        0.231,
        0.179,
        0.46900000000000003
      ]
    },
    {
      "face": "deck",
      "fixed": false,
      "mass": 30.5,
      "name": "PCU",
      "position": [
        -0.28555748436734707,
        -0.316397157762021,
        1.0
      ],
      "rotation": "free",
      "rotation_deg": -15.244266151415095,
      "shape": "box",
      "size": [
        0.46900000000000003,
        0.244,
        0.2
      ]
    },
    {
      "face": "deck",
      "fixed": false,
      "mass": 17.5,
      "name": "OBC",
      "position": [
        -0.4800663929419823,
        0.40475228024786203,
        1.03
      ],
      "rotation": "free",
      "rotation_deg": 179.96029322775018,
      "shape": "box",
      "size": [
        0.18,
        0.169,
        0.26
      ]
    },
    {
      "face": "deck",
      "fixed": false,
      "height": 0.125,
      "mass": 8.75,
      "name": "RW1",
      "position": [
        0.4108103903578562,
        0.1514142194503921,
        0.9625
      ],
      "radius": 0.17300000000000001,
      "rotation": "fixed",
      "rotation_deg": 0.0,
      "shape": "cylinder"
    },
    {
      "face": "deck",
      "fixed": true,
      "mass": 2.0,
      "name": "BRK",
      "position": [
        0.45,
        -0.38,
        0.925
      ],
      "rotation": "fixed",
      "rotation_deg": 0.0,
      "shape": "box",
      "size": [
        0.1,
        0.1,
        0.05
      ]
    }
  ],
  "constraints": [
    {
      "limit": -1e-06,
      "margin": 0.007944893657241934,
      "name": "separation deck: BAT2 | RW1",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.007943893657241935
    },
    {
      "limit": -1e-06,
      "margin": 0.07324162304933543,
      "name": "separation deck: 14 other pairs (bounding boxes apart, the value is the smallest box gap)",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.07324062304933543
    },
    {
      "limit": -1e-06,
      "margin": 0.06143129249850908,
      "name": "inside deck: BAT1",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.06143029249850908
    },
    {
      "limit": -1e-06,
      "margin": 0.013616913914374832,
      "name": "keep-out deck[0]: BAT1",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.013615913914374833
    },
    {
      "limit": -1e-06,
      "margin": 0.021135324496515673,
      "name": "inside deck: BAT2",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.021134324496515672
    },
    {
      "limit": -1e-06,
      "margin": 0.059435366900887104,
      "name": "keep-out deck[0]: BAT2",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.0594343669008871
    },
    {
      "limit": -1e-06,
      "margin": 0.00423839959212005,
      "name": "inside deck: PCU",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.00423739959212005
    },
    {
      "limit": -1e-06,
      "margin": 0.008348254787191116,
      "name": "keep-out deck[0]: PCU",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.008347254787191116
    },
    {
      "limit": -1e-06,
      "margin": 0.010686368796465588,
      "name": "inside deck: OBC",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.010685368796465589
    },
    {
      "limit": -1e-06,
      "margin": 0.2546980242968357,
      "name": "keep-out deck[0]: OBC",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.2546970242968357
    },
    {
      "limit": -1e-06,
      "margin": 0.01619060964214375,
      "name": "inside deck: RW1",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.01618960964214375
    },
    {
      "limit": -1e-06,
      "margin": 0.014826813169741852,
      "name": "keep-out deck[0]: RW1",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.014825813169741853
    },
    {
      "limit": -1e-06,
      "margin": 0.070001,
      "name": "inside deck: BRK",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.06999999999999999
    },
    {
      "limit": -1e-06,
      "margin": 0.26855668649856695,
      "name": "keep-out deck[0]: BRK",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.268555686498567
    },
    {
      "limit": 0.005,
      "margin": 0.0001878160033707884,
      "name": "com x error |x_m - x_e|",
      "satisfied": true,
      "sense": "<=",
      "unit": "m",
      "value": 0.004812183996629212
    },
    {
      "limit": 0.005,
      "margin": 0.0031058031112756544,
      "name": "com y error |y_m - y_e|",
      "satisfied": true,
      "sense": "<=",
      "unit": "m",
      "value": 0.0018941968887243455
    },
    {
      "limit": 0.45,
      "margin": 0.0017402526174749022,
      "name": "near PCU - BAT1",
      "satisfied": true,
      "sense": "<=",
      "unit": "m",
      "value": 0.4482597473825251
    },
    {
      "limit": 0.6,
      "margin": 0.13905864641981092,
      "name": "far BAT1 - BAT2",
      "satisfied": true,
      "sense": ">=",
      "unit": "m",
      "value": 0.7390586464198109
    }
  ],
  "description": "small deck, 5 components",
  "domains": [
    {
      "face": "deck",
      "keep_outs": [
        {
          "center": [
            0.0,
            0.0
          ],
          "radius": 0.25,
          "shape": "circle"
        }
      ],
      "outline": {
        "center": [
          0.0,
          0.0
        ],
        "rotation_deg": 0.0,
        "shape": "rectangle",
        "size": [
          1.2,
          1.0
        ]
      },
      "side": "above",
      "z": 0.9
    }
  ],
  "feasible": true,
  "fixed_parts": [
    {
      "height": 1.0,
      "mass": 300.0,
      "name": "tank",
      "position": [
        0.0,
        0.0,
        0.3
      ],
      "radius": 0.4,
      "rotation_deg": 0.0,
      "shape": "cylinder"
    }
  ],
  "format": "satlayout-layout-result-1",
  "mass_properties": {
    "com": [
      -0.004812183996629212,
      -0.0018941968887243455,
      0.5178910447761194
    ],
    "frame": "body axes; inertia about the system CoM",
    "inertia": [
      [
        104.16718165397715,
        5.682520426431026e-15,
        -3.7980729672426605e-13
      ],
      [
        5.682520426431026e-15,
        100.29799235962254,
        -6.240841177174161e-14
      ],
      [
        -3.7980729672426605e-13,
        -6.240841177174161e-14,
        50.25132978909722
      ]
    ],
    "inertia_angles_rad": [
      0.0,
      0.0,
      0.0
    ],
    "mass": 1.0,
    "moments": {
      "Ixx": 104.16718165397715,
      "Iyy": 100.29799235962254,
      "Izz": 50.25132978909722
    },
    "principal_axes": [
      [
        7.04444580929763e-15,
        -1.4686591929535882e-15,
        -1.0
      ],
      [
        1.24206200879926e-15,
        1.0000000000000002,
        -1.4686591929535793e-15
      ],
      [
        1.0000000000000002,
        -1.2420620087993939e-15,
        7.044445809297605e-15
      ]
    ],
    "principal_axes_layout": "columns are the principal axes in body axes, in the order of principal_moments",
    "principal_moments": [
      50.25132978909722,
      100.29799235962255,
      104.16718165397715
    ],
    "principal_of_body_axis": [
      2,
      1,
      0
    ],
    "products": {
      "Ixy": -5.682520426431026e-15,
      "Ixz": 3.7980729672426605e-13,
      "Iyz": 6.240841177174161e-14
    },
    "products_convention": "Ixy = sum(m*x*y) about the CoM (positive-sum); the tensor holds -Ixy, -Iyz, -Ixz off the diagonal",
    "units": {
      "angles": "rad",
      "com": "m",
      "inertia": "kg*m^2",
      "mass": "kg"
    }
  },
  "objective": 4.478982289224387e-13,
  "objective_terms": {
    "moments": 0.0,
    "products": 1.0
  },
  "optimizer": {
    "circle_accuracy": 0.01,
    "iterations": 200,
    "local_evaluations": 400,
    "patience": 40,
    "penalty_growth": 10.0,
    "penalty_max": 1000000000000.0,
    "penalty_start": 10.0,
    "runs": 1,
    "seed": 1,
    "tolerance": 1e-06
  },
  "requirements": {
    "com": {
      "expected": [
        0.0,
        0.0
      ],
      "tolerance": [
        0.005,
        0.005
      ]
    },
    "far": [
      {
        "a": "BAT1",
        "b": "BAT2",
        "distance": 0.6
      }
    ],
    "near": [
      {
        "a": "PCU",
        "b": "BAT1",
        "distance": 0.45
      }
    ]
  },
  "runs": [
    {
      "annealing_steps": 50,
      "cpu_seconds": 0.067812,
      "deepest_overlap": 0.0,
      "feasible": true,
      "final_penalty": 10.0,
      "local_evaluations": 14628,
      "objective": 4.478982289224387e-13,
      "seconds": 0.15212685,
      "seed": 1
    }
  ],
  "source": "examples/layout/small-deck.yaml",
  "statistics": {
    "best_objective": 4.478982289224387e-13,
    "best_run_seed": 1,
    "feasible_runs": 1,
    "max_seconds": 0.15212685,
    "mean_seconds": 0.15212685,
    "median_cpu_seconds": 0.067812,
    "median_objective": 4.478982289224387e-13,
    "median_seconds": 0.15212685,
    "min_seconds": 0.15212685,
    "runs": 1,
    "success_rate": 1.0
  },
  "units": {
    "angle": "rad (rotation_deg: deg)",
    "inertia": "kg*m^2",
    "length": "m",
    "mass": "kg",
    "time": "s"
  }
}
