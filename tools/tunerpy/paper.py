"""The numbers Karam & Mjeed 2018 print (Tables 4 and 5), as docs/reproduction.md reads them.

Table 5's row labels are swapped in print (its "MISMC" row has ISMC's l values and the larger
ISE); here each row is filed under the controller it describes. The paper gives one l for the
theta loop (l1_theta = l2_theta = 1) and no boundary layer, learning rate or weight bound.
"""

# Optimizer settings of Tables 2 and 3: population (birds, nests) and iterations.
SETTINGS = {
    "mpso": {"population": 30, "iterations": 20},
    "mcs": {"population": 25, "iterations": 20},
}

# The modified algorithm each standard one is compared with, at the same evaluation count.
STANDARD_OF = {"mpso": "pso", "mcs": "cs"}

TABLES = {
    "mpso": {  # Table 4
        "ismc": {"lambda_x": 1.2, "lambda_theta": 0.8, "k_x": 42.7, "k_theta": 2, "l1_x": 3,
                 "l2_x": 1, "l1_theta": 1, "l2_theta": 1, "settling_time": 3.763, "ise": 0.03},
        "mismc": {"lambda_x": 1.36, "lambda_theta": 1.03, "k_x": 3.6, "k_theta": 1, "l1_x": 3,
                  "l2_x": 2, "l1_theta": 1, "l2_theta": 1, "settling_time": 2.37, "ise": 0.007},
    },
    "mcs": {  # Table 5, rows filed under the controller they describe
        "ismc": {"lambda_x": 1, "lambda_theta": 1, "k_x": 44, "k_theta": 1, "l1_x": 4.3,
                 "l2_x": 1, "l1_theta": 1, "l2_theta": 1, "settling_time": 3.1, "ise": 0.021},
        "mismc": {"lambda_x": 1.15, "lambda_theta": 1, "k_x": 4, "k_theta": 1, "l1_x": 3,
                  "l2_x": 1, "l1_theta": 1, "l2_theta": 1, "settling_time": 2.3, "ise": 0.0064},
    },
}

TABLE_NAME = {"mpso": "Table 4 (MPSO)", "mcs": "Table 5 (MCS)"}

# The paper prints no boundary layer; 0.05 is the one docs/controllers.md uses for its gains.
PAPER_PHI = 0.05

# The paper gives no search boxes. Its reproduction here searched the boxes that were the
# plugins' defaults when it was first run (docs/reproduction.md), uniformly in natural units from
# a uniform first swarm: tools/reproduce passes them explicitly, so that later default boxes, log
# scales and the warm start do not change the paper's set-up.
_SMC_BOX = {"lambda_x": (0.1, 5.0), "lambda_theta": (0.1, 5.0), "k_x": (-50.0, 50.0),
            "k_theta": (-50.0, 50.0), "l1_x": (-10.0, 10.0), "l2_x": (-10.0, 10.0),
            "l1_theta": (-10.0, 10.0), "l2_theta": (-10.0, 10.0), "phi": (0.005, 1.0)}
BOXES = {"ismc": dict(_SMC_BOX),
         "mismc": dict(_SMC_BOX, gamma=(0.0, 1e-3), weight_limit=(1.0, 100.0))}
