"""Figures of the plate."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from . import geometry

# The paper's plate (Methods): c = 0.7, R = 12 cm; drawn out to r = R.
PAPER_C, PAPER_R = 0.7, 0.12


def plate_at_angles(path: Path, angles_over_pi, *, c=PAPER_C, R=PAPER_R, r_edge=PAPER_R,
                    order=1, edge_phi=0.0) -> Path:
    """The constrained plate at several Bonnet angles, with one edge point's path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    r, phi = np.meshgrid(np.linspace(0, r_edge, 25), np.linspace(0, 2 * np.pi, 73))
    cycle = np.linspace(0, 2 * np.pi, 361)
    path_points = geometry.surface(r_edge, edge_phi, cycle, c, R, order=order)
    fig = plt.figure(figsize=(3.2 * len(angles_over_pi), 3.4))
    for i, a in enumerate(angles_over_pi):
        theta = a * np.pi
        xyz = geometry.surface(r, phi, theta, c, R, order=order)
        ax = fig.add_subplot(1, len(angles_over_pi), i + 1, projection="3d")
        ax.plot_surface(*(100 * xyz[..., k] for k in range(3)), cmap="viridis",
                        linewidth=0, antialiased=True, alpha=0.9)
        ax.plot(*(100 * path_points[:, k] for k in range(3)), color="red", lw=1)
        point = geometry.surface(r_edge, edge_phi, theta, c, R, order=order)
        ax.scatter(*(100 * point[k] for k in range(3)), color="red", s=12)
        ax.set_title(f"theta = {a:g} pi")
        ax.set_box_aspect((1, 1, 0.5))
        ax.set_axis_off()
    fig.suptitle("Enneper plate under the constrained Bonnet motion (red: an edge point's path)")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return path
