"""The visible fraction of the figure as the observer walks along a path, plotted to a PNG.

    python3 plot_path.py [OUT.png] [--steps 41]

The built-in scene (synvis.default_scene): the eye moves from x = -10 to x = 40 at z = -100, still
looking at the origin; the wall hides the figure for x from about 10 to 30. One Session, one scene
upload, one query per point (the observer changes, the scene does not). Matplotlib's Agg back end:
no display needed.
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import synvis  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output", nargs="?", default="visible_fraction.png")
    parser.add_argument("--steps", type=int, default=41)
    parser.add_argument("--algorithm", default="false-color", choices=synvis.ALGORITHMS)
    parser.add_argument("--context", default="auto")
    args = parser.parse_args()

    try:
        session = synvis.Session(context=args.context)
    except synvis.Error as e:
        print(e, file=sys.stderr)
        return e.exit_code
    xs, visible, hazy = [], [], []
    with session:
        scene = synvis.default_scene()
        session.set_scene(scene)
        observer = scene.observers[0]
        for i in range(args.steps):
            x = -10.0 + 50.0 * i / max(1, args.steps - 1)
            observer.eye = (x, 0.0, -100.0)
            figure = session.evaluate(observer, args.algorithm).target("figure")
            xs.append(x)
            visible.append(figure.visible_fraction)
            hazy.append(figure.hazy_fraction)

    fig, ax = plt.subplots(figsize=(7, 3.5), dpi=100)
    ax.plot(xs, visible, marker="o", markersize=3, label="visible")
    if any(hazy):
        ax.plot(xs, hazy, marker="s", markersize=3, label="hazy")
    ax.set_xlabel("eye x (m)")
    ax.set_ylabel("fraction of the figure's pixels")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title(f"figure seen from (x, 0, -100), {args.algorithm}")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output)
    print(f"{args.output}: {len(xs)} points, visible fraction {min(visible):.2f} .. {max(visible):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
