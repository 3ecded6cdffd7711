"""A World a simulation steps: the target walks across behind the wall, one frame per tick.

    python3 world_loop.py [--ticks 9] [--algorithm false-color]

The built-in scene (synvis.default_scene): the observer "eye" at (5, 0, -100) looks at the figure,
which walks from x = -20 to x = 20; the wall hides it on the way. Only the figure's matrix changes
each tick: nothing is uploaded again.
"""
import argparse
import sys

import synvis


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--ticks", type=int, default=9)
    parser.add_argument("--algorithm", default="false-color", choices=synvis.ALGORITHMS)
    parser.add_argument("--context", default="auto")
    args = parser.parse_args()

    try:
        session = synvis.Session(context=args.context, log=synvis.log_to_stderr())
    except synvis.Error as e:
        print(e, file=sys.stderr)
        return e.exit_code
    with session:
        world = synvis.World(session, synvis.default_scene(eye_x=5.0))
        figure = world.find_entity("figure")
        start = world.entity(figure).model  # the figure as the scene places it
        for tick in range(args.ticks):
            x = -20.0 + 40.0 * tick / max(1, args.ticks - 1)
            world.set_transform(figure, synvis.model_matrix(translate=(x, 0.0, 0.0)) @ start)
            frame = world.evaluate(args.algorithm)
            for seen in frame.observers:  # one per observer; targets in entity order
                for t in seen.targets:
                    print(f"tick {tick}: x = {x:6.1f}  {seen.observer} sees {t.name}: "
                          f"{t.visible:5d} of {t.total:5d} pixels ({t.visible_fraction:.2f}, {t.status})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
