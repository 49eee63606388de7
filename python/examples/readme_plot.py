# SPDX-License-Identifier: MIT
"""Draws docs/python-plot.png, the picture in the README's Python section: the paper's whale
under four schemes, each with submoments.plot. From the top of the sources:

    python python/examples/readme_plot.py [output.png]
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import submoments  # noqa: E402

WHALE = [(0, 0), (2, 0), (2, 1), ("1/3", "1/4"), (0, 1)]
SCHEMES = ["linear", "chaikin", "cubic-bspline", "four-point"]


def main(out):
    fig, grid = plt.subplots(2, 2, figsize=(9, 4.6))
    axes = grid.ravel()
    for ax, scheme in zip(axes, SCHEMES):
        submoments.plot(scheme, WHALE, ax=ax)
        area = submoments.area(scheme, WHALE, exact=True) if submoments.exact_available else None
        title = scheme if area is None else f"{scheme}: area {area}"
        ax.set_title(title, fontsize=10)
        ax.tick_params(labelsize=7)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.savefig(out, dpi=80)
    plt.close(fig)


if __name__ == "__main__":
    default = pathlib.Path(__file__).resolve().parents[2] / "docs" / "python-plot.png"
    main(sys.argv[1] if len(sys.argv) > 1 else default)
