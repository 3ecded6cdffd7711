"""`synvis batch` over a Dask cluster: the same time-stepped run, observers sharded across workers.

    python3 dask_batch.py SCENE FRAMES.jsonl OUT.jsonl [--workers 2] [--scheduler tcp://host:8786]

writes the lines `synvis batch SCENE --frames FRAMES.jsonl --no-timing` writes, in its order. Each
shard is one task: it makes its own Session and World on its worker, takes every N-th observer
(observer k goes to shard k % N, as `synvis batch --shard i/N` does), steps through every frames
line and returns its lines; the client merges them step by step, observers in scene order.

Without --scheduler it starts a local cluster (distributed.LocalCluster(n_workers=N,
processes=True)); with it, the workers of that scheduler (they need synvis installed, and the
scene and its meshes at the same path). One shard per worker unless --shards says otherwise.

Differences from the command line: the frames file is read whole by the client and must be a file
(not `-`); a frames line that is refused stops the run after the steps before it are written, as
the command line does, and the message says what is wrong in the command line's words, though not
always letter for letter (the JSON is read by Python's json module, and the line-length bound of
16 MiB is not checked).
"""

from __future__ import annotations

import argparse
import json
import math
import struct
import sys
from typing import Any, Optional

ENTITY_KEYS = ("transform", "visible", "target")
OBSERVER_KEYS = ("eye", "look_at", "up", "fov_y_deg", "width", "height", "near", "far", "range")
TRANSFORM_KEYS = ("translate", "rotate_deg", "scale")
FLOAT_MAX = 3.4028234663852886e38


class FrameError(Exception):
    """A frames line the command line would refuse: BadInput, exit code 2."""


def _describe(value: Any) -> str:
    text = json.dumps(value, separators=(",", ":"), ensure_ascii=False)
    return text if len(text) <= 60 else text[:57] + "..."


def _member(path: str, key: str) -> str:
    return key if not path else f"{path}.{key}"


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


class FrameLineReader:
    """One frames line, read as examples/synvis/batch_frames.cpp reads it."""

    def __init__(self, source: str, entity_names: set[str], observers: dict[str, Any]):
        self.source = source
        self.entity_names = entity_names
        self.observers = observers

    def expected(self, path: str, what: str, got: Any) -> FrameError:
        return FrameError(f"{self.source}: {path or '(document)'}: expected {what}, got {_describe(got)}")

    def problem(self, path: str, text: str) -> FrameError:
        return FrameError(f"{self.source}: {path or '(document)'}: {text}")

    def check_keys(self, obj: dict, path: str, allowed: tuple[str, ...]) -> None:
        for key in sorted(obj):
            if key not in allowed:
                names = ", ".join(f'"{k}"' for k in allowed)
                raise self.problem(_member(path, key), f"unknown key (expected one of {names})")

    def number(self, value: Any, path: str, what: str) -> float:
        if not _is_number(value) or not math.isfinite(value) or abs(value) > FLOAT_MAX:
            raise self.expected(path, what, value)
        return float(value)

    def point(self, value: Any, path: str, what: str = "[x, y, z] of finite numbers") -> tuple[float, float, float]:
        if not isinstance(value, list) or len(value) != 3:
            raise self.expected(path, what, value)
        x, y, z = (self.number(v, f"{path}[{i}]", what) for i, v in enumerate(value))
        return (x, y, z)

    def boolean(self, value: Any, path: str) -> bool:
        if not isinstance(value, bool):
            raise self.expected(path, "true or false", value)
        return value

    def transform(self, spec: Any, path: str):
        import synvis

        if not isinstance(spec, dict):
            raise self.expected(path, 'an object with "translate", "rotate_deg", "scale"', spec)
        self.check_keys(spec, path, TRANSFORM_KEYS)
        translate = self.point(spec["translate"], _member(path, "translate")) if "translate" in spec else (0.0, 0.0, 0.0)
        rotate = (
            self.point(spec["rotate_deg"], _member(path, "rotate_deg"), "[x, y, z] degrees, finite numbers")
            if "rotate_deg" in spec
            else (0.0, 0.0, 0.0)
        )
        scale: Any = 1.0
        if "scale" in spec:
            what = "a positive finite number or [sx, sy, sz]"
            s, scale_path = spec["scale"], _member(path, "scale")
            if isinstance(s, list):
                if len(s) != 3:
                    raise self.expected(scale_path, what, s)
                scale = tuple(self.number(v, f"{scale_path}[{i}]", what) for i, v in enumerate(s))
                if not all(v > 0 for v in scale):
                    raise self.expected(scale_path, what, s)
            else:
                scale = self.number(s, scale_path, what)
                if not scale > 0:
                    raise self.expected(scale_path, what, s)
        model = synvis.model_matrix(translate=translate, rotate_deg=rotate, scale=scale)
        if not (abs(model) <= FLOAT_MAX).all():
            raise self.expected(path, "a transform whose matrix is within float's range", spec)
        return model

    def read(self, root: Any) -> dict:
        if not isinstance(root, dict):
            raise self.expected("", 'an object with "step", "dt", "entities", "observers"', root)
        self.check_keys(root, "", ("step", "dt", "entities", "observers"))
        line: dict = {"step": None, "dt": None, "entities": [], "observers": []}
        if "step" in root:
            step = root["step"]
            if not isinstance(step, int) or isinstance(step, bool) or step < 0:
                raise self.expected("step", "a whole number >= 0", step)
            line["step"] = step
        if "dt" in root:
            dt = self.number(root["dt"], "dt", "a number of seconds >= 0")
            if dt < 0:
                raise self.expected("dt", "a number of seconds >= 0", root["dt"])
            line["dt"] = dt
        if "entities" in root:
            entities = root["entities"]
            if not isinstance(entities, dict):
                raise self.expected("entities", "an object of entity name -> changes", entities)
            for name in sorted(entities):
                line["entities"].append(self.entity(name, entities[name], _member("entities", name)))
        if "observers" in root:
            observers = root["observers"]
            if not isinstance(observers, dict):
                raise self.expected("observers", "an object of observer name -> changes", observers)
            for name in sorted(observers):
                line["observers"].append(self.observer(name, observers[name], _member("observers", name)))
        return line

    def entity(self, name: str, spec: Any, path: str) -> dict:
        if name not in self.entity_names:
            raise self.problem(path, "expected the name of an object in the scene (no object is called that)")
        if not isinstance(spec, dict):
            raise self.expected(path, 'an object with "transform", "visible", "target"', spec)
        self.check_keys(spec, path, ENTITY_KEYS)
        update: dict = {"name": name}
        if "transform" in spec:
            update["model"] = self.transform(spec["transform"], _member(path, "transform"))
        if "visible" in spec:
            update["visible"] = self.boolean(spec["visible"], _member(path, "visible"))
        if "target" in spec:
            update["target"] = self.boolean(spec["target"], _member(path, "target"))
        return update

    def observer(self, name: str, spec: Any, path: str):
        import copy

        current = self.observers.get(name)
        if current is None:
            raise self.problem(path, "expected the name of an observer in the scene (no observer is called that)")
        if not isinstance(spec, dict):
            raise self.expected(path, 'an object with "eye", "look_at", ...', spec)
        self.check_keys(spec, path, OBSERVER_KEYS)
        o = copy.copy(current)
        for key in ("eye", "look_at", "up"):
            if key in spec:
                setattr(o, key, self.point(spec[key], _member(path, key)))
        view = [a - b for a, b in zip(o.look_at, o.eye)]
        if not (math.hypot(*view) > 1e-6 * max(1.0, math.hypot(*o.eye))):
            raise self.problem(_member(path, "look_at"), "expected a point different from eye")
        norm = math.hypot(*view)
        d = [v / norm for v in view]
        up = o.up
        cross = (d[1] * up[2] - d[2] * up[1], d[2] * up[0] - d[0] * up[2], d[0] * up[1] - d[1] * up[0])
        if not (math.hypot(*cross) > 1e-6 * math.hypot(*up)) or not (math.hypot(*up) > 0.0):
            raise self.problem(_member(path, "up"), "expected a non-zero vector not parallel to the view direction")
        if "fov_y_deg" in spec:
            what = "a number of degrees in (0, 180)"
            degrees = self.number(spec["fov_y_deg"], _member(path, "fov_y_deg"), what)
            if not 0.0 < degrees < 180.0:
                raise self.expected(_member(path, "fov_y_deg"), what, spec["fov_y_deg"])
            o.fov_y_deg = degrees
        for key in ("width", "height"):
            if key in spec:
                value = spec[key]
                what = "an integer in [1, 16384]"
                if not _is_number(value) or not math.isfinite(value) or math.floor(value) != value or not 1 <= value <= 16384:
                    raise self.expected(_member(path, key), what, value)
                setattr(o, key, int(value))
        for key, attribute in (("near", "near_plane"), ("far", "far_plane"), ("range", "range")):
            if key in spec:
                metres = self.number(spec[key], _member(path, key), "a positive finite number")
                # Held as float: a value that rounds to 0 there is refused here, naming its key.
                if not metres > 0.0 or not struct.unpack("f", struct.pack("f", metres))[0] > 0.0:
                    raise self.expected(_member(path, key), "a positive finite number (at least 2^-149, float's least)",
                                        spec[key])
                setattr(o, attribute, metres)
        if not o.far_plane > o.near_plane:
            raise self.problem(_member(path, "far"), "expected far greater than near")
        return name, o


def run_shard(
    scene_path: str,
    frames_name: str,
    frame_texts: list[str],
    shard_index: int,
    shard_count: int,
    algorithm: str,
    context: str,
    backend: str,
    default_dt: float,
    seed: Optional[int],
) -> dict:
    """One shard's whole batch, on whichever worker runs it: its lines as (ordinal, observer index,
    text), and the error that stopped it (None, or kind, message, exit code and the ordinal of the
    step that failed)."""
    import synvis

    lines: list[tuple[int, int, str]] = []
    ordinal = 0

    def failed(e: BaseException, kind: str, code: int) -> dict:
        return {"lines": lines, "error": {"kind": kind, "message": str(e), "exit_code": code, "ordinal": ordinal}}

    try:
        scene = synvis.load_scene(scene_path)
        if seed is not None:
            scene.detection.seed = seed
        model = scene.detection
        session = synvis.Session(context=context, backend=backend)
    except synvis.Error as e:
        return failed(e, e.kind, e.exit_code)
    with session:
        try:
            world = synvis.World(session, scene)
        except synvis.Error as e:
            return failed(e, e.kind, e.exit_code)
        all_ids = world.observer_ids()
        observer_ids: dict[str, int] = {}
        observers: dict[str, synvis.Observer] = {}
        mine: list[int] = []
        for k, observer in enumerate(scene.observers):
            observer_ids[observer.name] = all_ids[k]
            observers[observer.name] = observer
            if k % shard_count == shard_index:
                mine.append(k)
        entity_names = {o.name for o in scene.objects}
        seen: dict[tuple[str, str], float] = {}
        time_s = 0.0
        for line_number, text in enumerate(frame_texts, start=1):
            source = f"{frames_name}:{line_number}"
            if text.strip(" \t\r") == "":
                continue  # blank lines carry no step
            try:
                try:
                    root = json.loads(text)
                except ValueError as e:
                    raise FrameError(f"{source}: (line): expected one JSON object on the line: {e}") from None
                line = FrameLineReader(source, entity_names, observers).read(root)
                for update in line["entities"]:
                    entity = world.find_entity(update["name"])
                    if "model" in update:
                        world.set_transform(entity, update["model"])
                    if "visible" in update:
                        world.set_visible(entity, update["visible"])
                    if "target" in update:
                        world.set_target(entity, update["target"])
                for name, observer in line["observers"]:
                    world.set_observer(observer_ids[name], observer)
            except FrameError as e:
                return failed(e, "bad_input", 2)
            except synvis.Error as e:
                return failed(synvis.Error(f"{source}: {e}"), e.kind, e.exit_code)
            for name, observer in line["observers"]:
                observers[name] = observer
            step = line["step"] if line["step"] is not None else ordinal
            dt = line["dt"] if line["dt"] is not None else default_dt
            try:
                frame = world.evaluate(algorithm, [all_ids[k] for k in mine])
            except synvis.Error as e:
                return failed(synvis.Error(f"{source}: {e}"), e.kind, e.exit_code)
            for k, result in zip(mine, frame.observers):
                observer = observers[result.observer]
                for target in result.targets:
                    key = (result.observer, target.name)
                    total = seen.get(key, 0.0)
                    if target.visible + target.hazy > 0:
                        total += dt
                    seen[key] = total
                    target.detection = synvis.assess_detection(target, observer, model, total, result.samples_per_pixel)
                lines.append((ordinal, k, synvis.batch_line(step, time_s, result, timing=False)))
            time_s += dt
            ordinal += 1
    return {"lines": lines, "error": None}


def main(argv: Optional[list[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene", help="Scene file (JSON, \"synvis_scene\": 1)")
    parser.add_argument("frames", help="One JSON object per line: what changes at each step")
    parser.add_argument("output", help="Where the JSON lines go (- for stdout)")
    parser.add_argument("--workers", type=int, default=2, help="Local cluster's worker processes (default 2)")
    parser.add_argument("--shards", type=int, default=None, help="Shards (default: one per worker)")
    parser.add_argument("--scheduler", default=None, help="A running scheduler's address, e.g. tcp://host:8786")
    parser.add_argument("--algorithm", default="color", choices=["color", "false-color", "hazy"])
    parser.add_argument("--context", default="auto")
    parser.add_argument("--backend", default="auto")
    parser.add_argument("--dt", type=float, default=1.0, help="Seconds a step lasts where its line gives no \"dt\"")
    parser.add_argument("--seed", type=int, default=None, help="Seed of the detection levels' draws")
    args = parser.parse_args(argv)
    if args.dt < 0:
        parser.error("--dt: expected a number of seconds >= 0")

    try:
        with open(args.frames, encoding="utf-8") as f:
            frame_texts = f.read().split("\n")
    except OSError as e:
        print(f"synvis: --frames {args.frames}: cannot be read ({e.strerror})", file=sys.stderr)
        return 2
    if frame_texts and frame_texts[-1] == "":
        frame_texts.pop()  # the newline that ends the last line starts no line

    from distributed import Client, LocalCluster

    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        workers = sorted(client.scheduler_info()["workers"])
        if not workers:
            print("synvis: the Dask cluster has no workers", file=sys.stderr)
            return 3
        count = args.shards or len(workers)
        futures = [
            client.submit(
                run_shard,
                args.scene,
                args.frames,
                frame_texts,
                i,
                count,
                args.algorithm,
                args.context,
                args.backend,
                args.dt,
                args.seed,
                workers=[workers[i % len(workers)]],
                pure=False,
            )
            for i in range(count)
        ]
        shards = client.gather(futures)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

    # Steps before the first that failed anywhere are written whole, as the command line leaves them.
    errors = [s["error"] for s in shards if s["error"] is not None]
    first_error = min(errors, key=lambda e: e["ordinal"]) if errors else None
    lines = sorted(line for s in shards for line in s["lines"])
    if first_error is not None:
        lines = [line for line in lines if line[0] < first_error["ordinal"]]
    out = sys.stdout if args.output == "-" else open(args.output, "w", encoding="utf-8", newline="\n")
    try:
        for _, _, text in lines:
            out.write(text + "\n")
    finally:
        if out is not sys.stdout:
            out.close()
    if first_error is not None:
        print(f"synvis: {first_error['message']}", file=sys.stderr)
        if first_error["kind"] == "unavailable":
            print("synvis: hint: `synvis info` shows what works here; --context and --backend choose another", file=sys.stderr)
        return first_error["exit_code"]
    return 0


if __name__ == "__main__":
    sys.exit(main())
