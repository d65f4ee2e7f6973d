"""The fitness plot of a run: best, mean and median fitness over generations (PNG)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any


def plot_fitness(rows: list[dict[str, Any]], path: Path) -> Path:
    """Draw ``fitness.png`` from log rows (matplotlib, Agg backend, no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    generations = [row["generation"] for row in rows]
    figure, axes = plt.subplots(figsize=(7, 4), dpi=100)
    for key, label, style in (
        ("best_fitness", "best", "-"),
        ("median_fitness", "median", "--"),
        ("mean_fitness", "mean", ":"),
    ):
        values = [row[key] if row[key] is not None else math.nan for row in rows]
        axes.plot(generations, values, style, label=label)
    axes.set_xlabel("generation")
    axes.set_ylabel("fitness")
    axes.grid(alpha=0.3)
    axes.legend(loc="best")
    figure.tight_layout()
    tmp = path.with_name(f".{path.name}.tmp.png")
    figure.savefig(tmp)
    plt.close(figure)
    tmp.replace(path)
    return path
