"""The README's library example in Python: the default scene, eye at x = 5, one false-colour query."""
import sys

import synvis


def main() -> int:
    def log(level: str, message: str) -> None:
        if level != "debug":
            print(f"synvis: {message}", file=sys.stderr)

    try:
        session = synvis.Session(log=log)  # context and back end "auto": the first that works here
    except synvis.Error as e:  # never aborts the host
        print(e, file=sys.stderr)
        return e.exit_code
    with session:
        scene = synvis.default_scene(eye_x=5.0)  # or synvis.load_scene("scene.json")
        session.set_scene(scene)
        result = session.evaluate(scene.observers[0], "false-color")
        for t in result.targets:
            print(f"{t.name}: {t.visible} of {t.total} pixels visible ({t.status})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
