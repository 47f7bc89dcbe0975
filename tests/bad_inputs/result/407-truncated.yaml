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
      "satisfied": 