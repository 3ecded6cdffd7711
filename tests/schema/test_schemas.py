#!/usr/bin/env python3
"""The JSON Schemas in docs/schema/ against the readers and writers they describe.

    test_schemas.py --source SOURCE_DIR [--synvis PATH_TO_SYNVIS]

Without --synvis (ctest entry `schema`, tier unit): each schema is a valid 2020-12 schema; every
scene file the project ships or tests with validates against scene.schema.json; every document in
tests/schema/good/ validates and every one in tests/schema/bad/ is refused, at the JSON path the
manifest below names; the frames lines likewise against frames.schema.json; and the documents in
tests/schema/bad/beyond-schema/ (mistakes JSON Schema cannot express) are accepted by the schema, so
that the list of what the schema cannot say stays true.

With --synvis (ctest entry `schema-gl`, tier gl), the same, and then the real readers and writers:
`synvis run` refuses every bad scene with exit 2 naming the same JSON path, and runs every good one
(exit 0) whose output validates against results.schema.json; `synvis batch` refuses every bad frames
line with exit 2 and runs the good ones; the output of `synvis run --json` (default scene, effects.json
with every algorithm) and of `synvis batch` (patrol, with and without timing) validates.

Exit 0: passed; 1: a check failed (each failure names the document and the schema error);
77: skipped (jsonschema is not importable, or --synvis given and no GL context can be made here).
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile
import time

try:
    import jsonschema
    from jsonschema import Draft202012Validator
except ImportError as error:  # pragma: no cover - the skip path
    print(f"skipped: the Python module jsonschema (Draft 2020-12) is not importable: {error}")
    sys.exit(77)

SKIP = 77
EXIT_BAD_INPUT = 2
EXIT_UNAVAILABLE = 3

# Every document in tests/schema/bad/: the JSON path (as synvis writes it in its messages) of its one
# mistake. The reader must name this path; the schema must report an error at this path or at one
# above it (a missing key is reported at its parent, an unknown key at its object, a oneOf at its
# value), unless a pair (reader's path, schema's path) gives the schema's own: the reader names the
# other end of a relation (far for a near past the default far), or None where its message names no
# path (then only exit 2 is checked).
BAD_SCENES = {
    "alpha-negative.json": "materials.m.alpha",
    "ambient-light-with-shadows.json": "lights[0].shadows",
    "background-two-numbers.json": "background",
    "box-negative-size.json": "meshes.b.box[1]",
    "color-above-one.json": "materials.m.color[0]",
    "detection-ring-0.json": "detection.ring_px",
    "detection-seed-negative.json": "detection.seed",
    "detection-unknown-key.json": "detection.threshold",
    "eye-beyond-float.json": "observers[0].eye[0]",
    "far-below-default-near.json": "observers[0].far",
    "fog-negative-density.json": "fog.density",
    "fov-180.json": "observers[0].fov_y_deg",
    "gltf-mesh-negative-index.json": "meshes.m.mesh",
    "gltf-mesh-without-gltf.json": "meshes.m.mesh",
    "heightfield-missing-height.json": "meshes.dem.heightfield.height",
    "heightfield-size-zero.json": "meshes.dem.heightfield.size[0]",
    "import-missing-gltf.json": "imports[0].gltf",
    "import-target-empty.json": "imports[0].targets[1]",
    "import-unknown-key.json": "imports[0].scale",
    "imports-not-an-array.json": "imports",
    "light-negative-color.json": "lights[1].color[2]",
    "light-unknown-type.json": "lights[0].type",
    "light-without-direction.json": "lights[0].direction",
    "mesh-two-kinds.json": "meshes.b",
    "missing-eye.json": "observers[0].eye",
    "near-beyond-default-far.json": ("observers[0].far", "observers[0].near"),
    "near-zero.json": "observers[0].near",
    "object-missing-material.json": "objects[0].material",
    "object-unknown-key.json": "objects[0].visible",
    "observers-empty.json": "observers",
    "quad-three-numbers.json": "meshes.b.quad",
    "rotate-two-numbers.json": "objects[0].transform.rotate_deg",
    "scale-zero.json": "objects[0].transform.scale",
    "sensor-empty.json": "detection.sensor",
    "sensor-zero-contrast.json": "observers[0].sensor[0][0]",
    "sphere-3-segments.json": "meshes.b.sphere.segments",
    "sphere-fractional-segments.json": "meshes.b.sphere.segments",
    "texture-empty-path.json": "materials.m.texture",
    "unknown-observer-key.json": "observers[0].zoom",
    "unknown-top-level-key.json": "camera",
    "up-zero.json": "observers[0].up",
    "version-2.json": "synvis_scene",
    "version-missing.json": "synvis_scene",
    "width-a-string.json": "observers[0].width",
    "width-zero.json": "observers[0].width",
}

# Lines `synvis batch docs/scenes/patrol.json` refuses and frames.schema.json refuses too.
BAD_FRAMES = {
    "frames-dt-negative.jsonl": "dt",
    "frames-entities-array.jsonl": "entities",
    "frames-entity-unknown-key.jsonl": "entities.runner.color",
    "frames-not-an-object.jsonl": "(document)",
    "frames-observer-fov-zero.jsonl": "observers.tower.fov_y_deg",
    "frames-observer-name-key.jsonl": "observers.tower.name",
    "frames-observer-near-zero.jsonl": "observers.tower.near",
    # Refused when the step is drawn (the observer's check), in a message without the JSON path.
    "frames-observer-near-rounds-to-zero.jsonl": (None, "observers.tower.near"),
    "frames-observer-up-zero.jsonl": "observers.tower.up",
    "frames-observer-width-zero.jsonl": "observers.tower.width",
    "frames-scale-zero.jsonl": "entities.runner.transform.scale",
    "frames-step-fraction.jsonl": "step",
    "frames-step-negative.jsonl": "step",
    "frames-translate-two-numbers.jsonl": "entities.runner.transform.translate",
    "frames-unknown-key.jsonl": "time",
    "frames-visible-a-string.jsonl": "entities.medic.visible",
}

# tests/schema/bad/beyond-schema/: what the reader refuses and the schema cannot say (see the schemas'
# descriptions). The schema accepts each; the reader refuses each at this path.
BEYOND_SCENES = {
    "duplicate-key.json": "observers[0].width",
    "duplicate-object-name.json": "objects[1].name",
    "far-below-near.json": "observers[0].far",
    "gltf-file-missing.json": "meshes.m.gltf",
    "gltf-unknown-mesh-name.json": "meshes.m.mesh",
    "heightfield-low-above-high.json": "meshes.dem.heightfield.height",
    "heightfield-png-missing.json": "meshes.dem.heightfield.png",
    "import-name-taken.json": "imports[0].gltf",
    "import-target-matches-nothing.json": "imports[0].targets[0]",
    "look-at-is-eye.json": "observers[0].look_at",
    "n50-out-of-order.json": "detection.n50",
    "obj-file-missing.json": "meshes.b.obj",
    "seed-written-as-float.json": "detection.seed",
    "sensor-contrast-not-increasing.json": "detection.sensor[1][0]",
    "two-unnamed-observers.json": "observers[1].name",
    "unknown-mesh-name.json": "objects[0].mesh",
    "up-parallel-to-view.json": "observers[0].up",
}
BEYOND_FRAMES = {
    "frames-far-below-near.jsonl": "observers.tower.far",
    "frames-look-at-is-eye.jsonl": "observers.tower.look_at",
    "frames-step-written-as-float.jsonl": "step",
    "frames-unknown-entity.jsonl": "entities.nobody",
    "frames-unknown-observer.jsonl": "observers.lighthouse",
}

# Scene files beside the good frames files they are run with.
FRAMES_SCENE = "docs/scenes/patrol.json"


class Checks:
    def __init__(self, source):
        self.source = source
        self.failures = []
        self.counts = {}

    def count(self, what, n=1):
        self.counts[what] = self.counts.get(what, 0) + n

    def fail(self, message):
        self.failures.append(message)
        print("FAIL: " + message, flush=True)

    def rel(self, path):
        return os.path.relpath(path, self.source)


def reader_path(path_items):
    """A jsonschema error path as synvis writes a JSON path: observers[0].eye."""
    text = ""
    for item in path_items:
        if isinstance(item, int):
            text += f"[{item}]"
        else:
            text += ("." if text else "") + str(item)
    return text


def path_covers(schema_path, wanted):
    """Whether an error at schema_path is about wanted: the same value or one that holds it."""
    if schema_path == wanted:
        return True
    if schema_path == "":
        return "." not in wanted and "[" not in wanted  # a top-level key, reported at the document
    return wanted.startswith(schema_path + ".") or wanted.startswith(schema_path + "[")


def describe(error):
    where = "/" + "/".join(str(p) for p in error.absolute_path)
    return f"at {where}: {error.message}"


class RepeatedKey(ValueError):
    pass


def no_repeats(pairs):
    """An object_pairs_hook: the scene reader refuses a repeated key, which json and JSON Schema let by."""
    seen = set()
    for key, _ in pairs:
        if key in seen:
            raise RepeatedKey(f"the key {key!r} appears twice in one object (the scene reader refuses that)")
        seen.add(key)
    return dict(pairs)


def load_json(path, repeats_allowed=False):
    with open(path, encoding="utf-8") as f:
        return json.load(f, object_pairs_hook=None if repeats_allowed else no_repeats)


def load_checked(checks, path, repeats_allowed=False):
    """The document, or None after a failure naming it."""
    try:
        return load_json(path, repeats_allowed)
    except (OSError, ValueError) as error:
        checks.fail(f"{checks.rel(path)}: cannot be read as JSON: {error}")
        return None


def frame_lines(checks, path):
    """(line number, parsed line) for every non-blank line; a line that is not JSON is a failure."""
    lines = []
    with open(path, encoding="utf-8") as f:
        for number, text in enumerate(f, 1):
            if not text.strip(" \t\r\n"):
                continue  # synvis batch skips blank lines
            try:
                lines.append((number, json.loads(text)))
            except ValueError as error:
                checks.fail(f"{checks.rel(path)}:{number}: not a JSON value: {error}")
    return lines


def sub_validator(schema, definition):
    """A validator for one of the schema's $defs, the rest of the schema kept for its $refs."""
    narrowed = dict(schema)
    narrowed.pop("oneOf", None)
    narrowed["$ref"] = "#/$defs/" + definition
    return Draft202012Validator(narrowed)


def check_valid(checks, validator, document, name, schema_name):
    errors = sorted(validator.iter_errors(document), key=lambda e: [str(p) for p in e.absolute_path])
    if errors:
        # A value checked under two $refs (a target as result and as run or batch target) errs twice.
        messages = list(dict.fromkeys(describe(e) for e in errors))
        checks.fail(f"{name} does not validate against {schema_name}: " + "; ".join(messages[:3]))
        return False
    return True


def check_refused(checks, validator, document, name, schema_name, wanted):
    errors = list(validator.iter_errors(document))
    if not errors:
        checks.fail(f"{name}: {schema_name} accepts it, but it has a mistake at {wanted}")
        return False
    paths = [reader_path(e.absolute_path) for e in errors]
    if not any(path_covers(p, wanted) for p in paths):
        checks.fail(f"{name}: {schema_name} refuses it, but not at {wanted}: " + "; ".join(describe(e) for e in errors[:3]))
        return False
    return True


# --- without synvis ---------------------------------------------------------------------------


def static_checks(checks, schemas):
    src = checks.source
    for name, schema in schemas.items():
        try:
            Draft202012Validator.check_schema(schema)
        except jsonschema.exceptions.SchemaError as error:
            checks.fail(f"docs/schema/{name} is not a valid 2020-12 schema: {error.message}")
            continue
        if schema.get("$schema") != "https://json-schema.org/draft/2020-12/schema":
            checks.fail(f"docs/schema/{name}: $schema is not the 2020-12 meta-schema")
        checks.count("schemas valid under the 2020-12 meta-schema")
    scene_schema, frames_schema = schemas["scene.schema.json"], schemas["frames.schema.json"]
    # frames.schema.json holds its own copies of the scene's shared definitions: they must not drift.
    for key in ("transform", "finite", "positive", "positive_as_float", "vec3", "nonzero_vec3", "image_side"):
        if frames_schema["$defs"].get(key) != scene_schema["$defs"].get(key):
            checks.fail(f"frames.schema.json $defs/{key} differs from scene.schema.json's")
    scene = Draft202012Validator(scene_schema)
    frames = Draft202012Validator(frames_schema)

    shipped = sorted(glob.glob(os.path.join(src, "docs/scenes/*.json")) +
                     glob.glob(os.path.join(src, "fuzz/corpus/scene/*.json")))
    if not shipped:
        checks.fail("no scene files found under docs/scenes and fuzz/corpus/scene")
    for path in shipped:
        document = load_checked(checks, path)
        if document is not None and check_valid(checks, scene, document, checks.rel(path), "scene.schema.json"):
            checks.count("shipped scene files valid")
    good = sorted(glob.glob(os.path.join(src, "tests/schema/good/*.json")))
    for path in good:
        document = load_checked(checks, path)
        if document is not None and check_valid(checks, scene, document, checks.rel(path), "scene.schema.json"):
            checks.count("good scene variants valid")

    bad_dir = os.path.join(src, "tests/schema/bad")
    check_manifest(checks, bad_dir, "*.json", BAD_SCENES)
    check_manifest(checks, bad_dir, "*.jsonl", BAD_FRAMES)
    check_manifest(checks, os.path.join(bad_dir, "beyond-schema"), "*.json", BEYOND_SCENES)
    check_manifest(checks, os.path.join(bad_dir, "beyond-schema"), "*.jsonl", BEYOND_FRAMES)
    for file, wanted in sorted(BAD_SCENES.items()):
        path = os.path.join(bad_dir, file)
        schema_path = wanted[1] if isinstance(wanted, tuple) else wanted
        document = load_checked(checks, path)
        if document is not None and check_refused(checks, scene, document, checks.rel(path), "scene.schema.json",
                                                  schema_path):
            checks.count("bad scenes refused by the schema")
    for file, wanted in sorted(BAD_FRAMES.items()):
        path = os.path.join(bad_dir, file)
        lines = frame_lines(checks, path)
        if len(lines) != 1:
            checks.fail(f"{checks.rel(path)}: expected one frames line, found {len(lines)}")
            continue
        schema_path = wanted[1] if isinstance(wanted, tuple) else wanted
        schema_path = "" if schema_path == "(document)" else schema_path
        if check_refused(checks, frames, lines[0][1], checks.rel(path), "frames.schema.json", schema_path):
            checks.count("bad frames lines refused by the schema")
    for file in sorted(BEYOND_SCENES):
        path = os.path.join(bad_dir, "beyond-schema", file)
        document = load_checked(checks, path, repeats_allowed=True)
        if document is not None and check_valid(checks, scene, document,
                                                checks.rel(path) + " (beyond the schema: accepted)", "scene.schema.json"):
            checks.count("beyond-schema scenes accepted by the schema")
    for file in sorted(BEYOND_FRAMES):
        path = os.path.join(bad_dir, "beyond-schema", file)
        for number, line in frame_lines(checks, path):
            if check_valid(checks, frames, line, f"{checks.rel(path)}:{number} (beyond the schema: accepted)",
                           "frames.schema.json"):
                checks.count("beyond-schema frames lines accepted by the schema")

    frames_files = [os.path.join(src, "docs/scenes/patrol-frames.jsonl")] + sorted(
        glob.glob(os.path.join(src, "tests/schema/good/*.jsonl")))
    for path in frames_files:
        for number, line in frame_lines(checks, path):
            if check_valid(checks, frames, line, f"{checks.rel(path)}:{number}", "frames.schema.json"):
                checks.count("frames lines valid")
    return good, frames_files


def check_manifest(checks, folder, pattern, manifest):
    present = {os.path.basename(p) for p in glob.glob(os.path.join(folder, pattern))}
    for missing in sorted(set(manifest) - present):
        checks.fail(f"{checks.rel(os.path.join(folder, missing))}: listed in test_schemas.py but not there")
    for unlisted in sorted(present - set(manifest)):
        checks.fail(f"{checks.rel(os.path.join(folder, unlisted))}: not listed in test_schemas.py (say where its mistake is)")


# --- with synvis ------------------------------------------------------------------------------


class GlUnavailable(Exception):
    pass


def run_synvis(synvis, args, timeout=180):
    """(exit code, stdout, stderr, seconds); exit code -1 where it ran past `timeout` seconds."""
    started = time.monotonic()
    try:
        done = subprocess.run([synvis] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
    except subprocess.TimeoutExpired:
        return -1, "", f"timed out after {timeout} s", time.monotonic() - started
    return done.returncode, done.stdout.decode("utf-8", "replace"), done.stderr.decode("utf-8", "replace"), \
        time.monotonic() - started


def check_reader_refuses(checks, synvis, command, path, wanted, what):
    rc, out, err, _ = run_synvis(synvis, command)
    name = checks.rel(path)
    if rc != EXIT_BAD_INPUT:
        checks.fail(f"{name}: `synvis {' '.join(command[:1])}` exited {rc}, expected {EXIT_BAD_INPUT} (bad input); "
                    f"stderr: {err.strip()[:300]}")
        return
    if out.strip():
        checks.fail(f"{name}: refused, but something was written on stdout: {out.strip()[:200]}")
    if wanted is not None and f": {wanted}:" not in err:
        checks.fail(f"{name}: refused, but the message does not name {wanted}: {err.strip()[:300]}")
        return
    checks.count(what)


def validate_output(checks, validator, text, name, kind):
    """Parses a run document (kind run_document) or batch lines (kind batch_line) and validates them."""
    if kind == "run_document":
        try:
            documents = [json.loads(text)]
        except json.JSONDecodeError as error:
            checks.fail(f"{name}: the output is not one JSON document: {error}")
            return []
        if not isinstance(documents[0], list):
            checks.fail(f"{name}: `synvis run --json` printed a {type(documents[0]).__name__}, expected an array")
            return []
    else:
        documents = []
        for number, line in enumerate(text.splitlines(), 1):
            try:
                documents.append(json.loads(line))
            except json.JSONDecodeError as error:
                checks.fail(f"{name}: output line {number} is not one JSON object: {error}")
                return []
    for number, document in enumerate(documents, 1):
        label = name if kind == "run_document" else f"{name}, output line {number}"
        if check_valid(checks, validator, document, label, f"results.schema.json#/$defs/{kind}"):
            checks.count("run documents valid" if kind == "run_document" else "batch output lines valid")
            note_targets(checks, document if kind == "run_document" else [document])
    return documents


def note_targets(checks, results):
    """Counts the kinds of target the valid output held, so the report shows what was exercised."""
    for result in results:
        for target in result.get("targets", []):
            checks.count(f"output targets with status {target.get('status')}")
            if "apparent_contrast" in target and target["apparent_contrast"] is None:
                checks.count("output targets with apparent_contrast null")
            if target.get("p_detect", 0) is None:
                checks.count("output targets with p_detect null")
            if target.get("depth_resolution_m", 0) is None:
                checks.count("output targets with depth_resolution_m null")


def synvis_checks(checks, synvis, schemas, good_scenes, frames_files):
    src = checks.source
    results_schema = schemas["results.schema.json"]
    whole = Draft202012Validator(results_schema)
    run_document = sub_validator(results_schema, "run_document")
    batch_line = sub_validator(results_schema, "batch_line")
    bad_dir = os.path.join(src, "tests/schema/bad")
    patrol = os.path.join(src, FRAMES_SCENE)

    # Bad scenes are refused before any context is made: no GL needed.
    for file, wanted in sorted(BAD_SCENES.items()):
        path = os.path.join(bad_dir, file)
        reader = wanted[0] if isinstance(wanted, tuple) else wanted
        check_reader_refuses(checks, synvis, ["run", path, "--json"], path, reader, "bad scenes refused by synvis run")
    for file, wanted in sorted(BEYOND_SCENES.items()):
        path = os.path.join(bad_dir, "beyond-schema", file)
        check_reader_refuses(checks, synvis, ["run", path, "--json"], path, wanted,
                             "beyond-schema scenes refused by synvis run")

    # From here on a context is needed: the first run says whether one can be made here.
    def run_json(args, name):
        rc, out, err, _ = run_synvis(synvis, args)
        if rc == EXIT_UNAVAILABLE:
            reasons = [line for line in err.strip().splitlines() if line and "hint:" not in line]
            raise GlUnavailable(reasons[0] if reasons else "exit 3")
        if rc != 0:
            checks.fail(f"{name}: `synvis {' '.join(args)}` exited {rc}, expected 0; stderr: {err.strip()[:400]}")
            return None
        checks.count("synvis runs")
        return out

    with tempfile.TemporaryDirectory() as scratch:
        written = os.path.join(scratch, "results.json")
        out = run_json(["run", "--json", "--size", "64x64", "--output", written], "the default scene")
        if out is not None:
            docs = validate_output(checks, run_document, out, "synvis run --json (default scene)", "run_document")
            # --output writes the same document as --json prints.
            if docs and load_checked(checks, written) != docs[0]:
                checks.fail("synvis run --json --output FILE: FILE does not hold the document printed on stdout")
    effects = os.path.join(src, "docs/scenes/effects.json")
    out = run_json(["run", effects, "--json", "--algorithm", "all", "--size", "64x64"], checks.rel(effects))
    if out is not None:
        docs = validate_output(checks, run_document, out, "synvis run effects.json --algorithm all", "run_document")
        if docs and len(docs[0]) != 3:
            checks.fail(f"synvis run effects.json --algorithm all: {len(docs[0])} results, expected 3 (one per algorithm)")
        if docs and not whole.is_valid(docs[0]):
            checks.fail("synvis run effects.json: the document is refused by results.schema.json as a whole")
    for path in good_scenes:
        out = run_json(["run", path, "--json", "--algorithm", "all"], checks.rel(path))
        if out is not None:
            validate_output(checks, run_document, out, f"synvis run {checks.rel(path)}", "run_document")
            checks.count("good scene variants run by synvis")

    # 24-bit depth (rtt-copy) cannot part the far box from the wall in front of it: depth_ambiguous
    # with its reason. A context without that back end leaves the status unexercised, nothing more.
    ambiguous = os.path.join(src, "tests/schema/good/depth-ambiguous.json")
    args = ["run", ambiguous, "--json", "--backend", "rtt-copy"]
    rc, out, err, _ = run_synvis(synvis, args)
    if rc == 0:
        checks.count("synvis runs")
        docs = validate_output(checks, run_document, out, f"synvis {' '.join(args[:1] + args[2:])} {checks.rel(ambiguous)}",
                               "run_document")
        if docs and not any(t["status"] == "depth_ambiguous" for r in docs[0] for t in r["targets"]):
            print(f"note: {checks.rel(ambiguous)} with --backend rtt-copy gave no depth_ambiguous target here")
    elif rc == EXIT_UNAVAILABLE:
        print("note: --backend rtt-copy is not available here; depth_ambiguous output is not exercised")
    else:
        checks.fail(f"synvis {' '.join(args)} exited {rc}, expected 0; stderr: {err.strip()[:400]}")

    frames_patrol = os.path.join(src, "docs/scenes/patrol-frames.jsonl")
    for timing in (False, True):
        args = ["batch", patrol, "--frames", frames_patrol] + ([] if timing else ["--no-timing"])
        out = run_json(args, "synvis " + " ".join(args[:1] + args[2:3]))
        if out is None:
            continue
        lines = validate_output(checks, batch_line, out, f"synvis batch patrol{'' if timing else ' --no-timing'}",
                                "batch_line")
        if any(("timing_ms" in line) != timing for line in lines):
            checks.fail(f"synvis batch {'with' if timing else 'with --no-timing'}: timing_ms "
                        f"{'missing from' if timing else 'present in'} some line")
        if lines and not all(whole.is_valid(line) for line in lines):
            checks.fail("synvis batch: a line is refused by results.schema.json as a whole")
    for path in frames_files[1:]:
        out = run_json(["batch", patrol, "--frames", path], checks.rel(path))
        if out is not None:
            validate_output(checks, batch_line, out, f"synvis batch patrol --frames {checks.rel(path)}", "batch_line")

    for file, wanted in sorted(BAD_FRAMES.items()):
        path = os.path.join(bad_dir, file)
        reader = wanted[0] if isinstance(wanted, tuple) else wanted
        check_reader_refuses(checks, synvis, ["batch", patrol, "--frames", path], path, reader,
                             "bad frames lines refused by synvis batch")
    for file, wanted in sorted(BEYOND_FRAMES.items()):
        path = os.path.join(bad_dir, "beyond-schema", file)
        check_reader_refuses(checks, synvis, ["batch", patrol, "--frames", path], path, wanted,
                             "beyond-schema frames lines refused by synvis batch")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source", required=True, help="the synvis source directory")
    parser.add_argument("--synvis", help="the built synvis binary: also check the real reader and output")
    options = parser.parse_args()
    source = os.path.abspath(options.source)
    started = time.monotonic()
    checks = Checks(source)
    schemas = {}
    for name in ("scene.schema.json", "frames.schema.json", "results.schema.json"):
        path = os.path.join(source, "docs/schema", name)
        try:
            schemas[name] = load_json(path)
        except (OSError, json.JSONDecodeError) as error:
            print(f"FAIL: docs/schema/{name}: cannot be read as JSON: {error}")
            return 1
    print(f"jsonschema {version()}, source {source}")
    good, frames_files = static_checks(checks, schemas)
    skipped = None
    if options.synvis:
        try:
            synvis_checks(checks, os.path.abspath(options.synvis), schemas, good, frames_files)
        except GlUnavailable as reason:
            skipped = f"no GL context can be made here (synvis exit 3: {reason})"
    for what, n in checks.counts.items():
        print(f"  {n:4d} {what}")
    print(f"{len(checks.failures)} failures, {time.monotonic() - started:.1f} s")
    if checks.failures:
        return 1
    if skipped:
        print("skipped: " + skipped)
        return SKIP
    return 0


def version():
    try:
        from importlib.metadata import version as package_version
        return package_version("jsonschema")
    except Exception:  # noqa: BLE001 - only for the report line
        return "?"


if __name__ == "__main__":
    sys.exit(main())
