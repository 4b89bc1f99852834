"""Report pieces: markdown tables with the paper's numbers beside ours, and PNG figures."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

os.environ.setdefault("MPLBACKEND", "Agg")


def table(header: list[str], rows: list[list[Any]]) -> str:
    def cell(v: Any) -> str:
        return f"{v:.2f}" if isinstance(v, float) else str(v)

    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell(v) for v in r) + " |" for r in rows]
    return "\n".join(lines)


def stats_rows(ours: dict[str, dict[str, Any]], paper: dict[str, tuple]) -> list[list[Any]]:
    rows = []
    for name, s in ours.items():
        p = paper.get(name)
        rows.append([name, s["leaves"], s["min_depth"], s["mean_depth"], s["max_depth"],
                     *(p if p else ("-",) * 4)])  # fmt: skip
    return rows


STATS_HEADER = [
    "tree",
    "leaves",
    "min",
    "mean",
    "max",
    "paper leaves",
    "paper min",
    "paper mean",
    "paper max",
]


def probability_figure(decisions: list[Any], actions: list[str], title: str, out: Path) -> Path:
    """Figures 10-12: one column of boxes per decision, gray level = probability."""
    import matplotlib.pyplot as plt

    rows = ["ball", "OG", "TG", "SE", "SW", "CE", "CW", "NE", "NW"]
    n = max(1, len(decisions))
    fig, axes = plt.subplots(1, n, figsize=(2.2 * n + 1, 4.2), squeeze=False)
    for k, d in enumerate(decisions):
        ax = axes[0][k]
        grid = []
        labels = []
        near = "abcde"
        far = "fghij"
        ball = d.landmarks.get("ball", {})
        grid.append([ball.get(v, 0.0) for v in far] + [ball.get("o", 0.0)] + [0.0] * 2)
        labels.append("ball far")
        grid.append([ball.get(v, 0.0) for v in near] + [0.0] * 3)
        labels.append("ball near")
        for r in rows[1:]:
            dist = d.landmarks.get(r, {})
            grid.append([dist.get(v, 0.0) for v in "abcdefg"] + [dist.get("o", 0.0)])
            labels.append(r)
        grid.append([d.probabilities.get(a, 0.0) for a in actions] + [0.0] * (8 - len(actions)))
        labels.append("action")
        ax.imshow(grid, cmap="Greys", vmin=0.0, vmax=1.0, aspect="auto")
        ax.set_title(f"{k + 1}: {d.action}" + (" *" if d.re_observed else ""), fontsize=8)
        ax.set_yticks(range(len(labels)))
        ax.set_yticklabels(labels if k == 0 else [""] * len(labels), fontsize=7)
        ax.set_xticks([])
    fig.suptitle(title + "  (* = looked for landmarks; last column: not seen)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)
    return out


def bar_figure(
    values: dict[str, float],
    title: str,
    ylabel: str,
    out: Path,
    paper: dict[str, float] | None = None,
) -> Path:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.5))
    keys = list(values)
    x = range(len(keys))
    left = [i - 0.2 for i in x] if paper else list(x)
    ax.bar(left, [values[k] for k in keys], width=0.4 if paper else 0.7, label="ours")
    if paper:
        ax.bar([i + 0.2 for i in x], [paper.get(k, 0.0) for k in keys], width=0.4, label="paper")
        ax.legend()
    ax.set_xticks(list(x))
    ax.set_xticklabels(keys)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)
    return out


def grid_figure(config: Any, out: Path) -> Path:
    """Figure 13: the sweep's grid of robot and ball positions on the field."""
    import matplotlib.pyplot as plt
    import numpy as np

    f = config.field
    xs = np.round(np.arange(-1.2, 1.2 + 1e-9, 0.15), 6)
    ys = np.round(np.arange(-0.75, 0.75 + 1e-9, 0.15), 6)
    gx, gy = np.meshgrid(xs, ys)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.add_patch(plt.Rectangle((-f.half_length_m, -f.half_width_m), f.length_m, f.width_m,
                               fill=False, color="k"))  # fmt: skip
    ax.plot(gx.ravel(), gy.ravel(), "k+", markersize=4)
    for lm in f.landmarks():
        ax.plot(lm.x_m, lm.y_m, "o" if lm.kind == "pole" else "s", color="tab:red")
    ax.set_aspect("equal")
    ax.set_title(
        "Figure 13: 187 positions x 24 headings (robot and ball never at one point)", fontsize=8
    )
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)
    return out
