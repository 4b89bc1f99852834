"""The paper's printed numbers, to print beside ours (Tables III-X, section 5)."""

from __future__ import annotations

EXP1_ACTION_TREE = {"leaves": 43, "min_depth": 1, "mean_depth": 4.91, "max_depth": 8}
TABLE_III = {
    "ball": (52, 2, 2.0, 2), "OG": (13, 1, 4.23, 8), "TG": (44, 1, 5.39, 8),
    "SE": (6, 1, 2.0, 3), "SW": (1, 0, 0.0, 0), "CE": (28, 2, 4.69, 8),
    "CW": (11, 1, 3.91, 8), "NE": (51, 1, 5.96, 8), "NW": (54, 2, 5.91, 8),
}  # fmt: skip
TABLE_IV = ["ball", "TG", "NE", "NW", "CW", "CE", "OG", "SE"]
TABLE_V = {
    "ball": ["ball", "act"],
    "OG": ["act", "NE", "TG", "NW", "CW", "CE", "OG", "SE"],
    "TG": ["TG", "act", "NE", "NW", "CE", "OG", "CW", "SE"],
    "SE": ["act", "CE", "NE", "OG", "NW", "TG", "CW", "SE"],
    "SW": [],
    "CE": ["act", "NE", "TG", "CE", "NW", "CW", "OG", "SE"],
    "CW": ["TG", "act", "NE", "NW", "CE", "CW", "OG", "SE"],
    "NE": ["NE", "act", "NW", "TG", "CE", "CW", "OG", "SE"],
    "NW": ["act", "NE", "TG", "NW", "CE", "OG", "SE", "CW"],
}
TABLE_VI = {"center": (12, 35, 18, 0.51), "left": (12, 31, 15, 0.48), "right": (16, 64, 38, 0.59)}
TABLE_VII = {"leaves": 586, "min_depth": 2, "mean_depth": 5.89, "max_depth": 9}
TABLE_VIII = {
    "ball": (403, 2, 2.0, 2), "OG": (958, 2, 7.58, 9), "TG": (1050, 2, 7.67, 9),
    "SE": (845, 2, 7.35, 9), "SW": (901, 2, 7.41, 9), "CE": (901, 2, 7.13, 9),
    "CW": (873, 2, 7.37, 9), "NE": (1031, 2, 7.60, 9), "NW": (980, 2, 7.55, 9),
}  # fmt: skip
TABLE_IX = ["ball", "TG", "OG", "SW", "SE", "NW", "NE", "CE", "CW"]
TABLE_X = {
    "ball": ["ball", "act"],
    "OG": ["OG", "SE", "SW", "TG", "NW", "CW", "NE", "CE", "act"],
    "TG": ["TG", "OG", "SE", "SW", "NW", "NE", "CW", "CE", "act"],
    "SE": ["SE", "OG", "TG", "SW", "CE", "NE", "NW", "CW", "act"],
    "SW": ["SW", "OG", "CW", "SE", "TG", "NW", "NE", "CE", "act"],
    "CE": ["CE", "SE", "OG", "TG", "NE", "SW", "NW", "act", "CW"],
    "CW": ["CW", "SW", "OG", "TG", "NW", "SE", "NE", "CE", "act"],
    "NE": ["TG", "NE", "OG", "SE", "CE", "NW", "SW", "CW", "act"],
    "NW": ["NW", "TG", "OG", "SW", "CW", "SE", "NE", "CE", "act"],
}
EXP1_DATA, EXP2_DATA, EXP2_ACTION_DATA = 80, 1364, 856
SWEEP_OBSERVATIONS, SWEEP_DECIDED = 834_768, 323_054
