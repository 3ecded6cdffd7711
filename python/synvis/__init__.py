"""synvis: which targets an observer sees, from rendered images.

The C++ library's API in Python: a :class:`Session` (a GL context and a back end) evaluates
observers against the targets of a :class:`Scene`; a :class:`World` is a scene a simulation steps.
Errors raise :class:`Error` (``kind``: "bad_input", "unavailable", "gl", "internal"); the library
never aborts the interpreter. docs/guide/python.md has the whole story.

    import synvis
    with synvis.Session() as session:
        scene = synvis.default_scene(eye_x=5)
        session.set_scene(scene)
        result = session.evaluate(scene.observers[0], "false-color")
        for t in result.targets:
            print(f"{t.name}: {t.visible} of {t.total} pixels visible ({t.status})")
"""

from __future__ import annotations

import logging as _logging
import sys as _sys
from typing import Callable, Optional

from ._synvis import (
    MAX_FAR_OVER_NEAR,
    ApparentContrast,
    BadInputError,
    DetectionModel,
    DetectionResult,
    Entity,
    Error,
    Fog,
    FrameResult,
    GLError,
    Image,
    InternalError,
    Light,
    Material,
    MeshData,
    Object,
    Observer,
    PassImage,
    PixelRect,
    QueryResult,
    Scene,
    SceneLimits,
    SensorPoint,
    Session,
    TargetResult,
    TimingMs,
    UnavailableError,
    World,
    __version__,
    assess_detection,
    assess_detections,
    backends,
    batch_line,
    contexts,
    default_scene,
    depth_range_problem,
    detection_draw,
    draw_level,
    eye_relative_model,
    info,
    load_scene,
    milliradians_per_pixel,
    model_matrix,
    model_view_projection,
    parse_scene,
    pass_image_background_color,
    pass_image_id_color,
    pass_image_other_color,
    resolvable_cycles_per_mrad,
    sensor_table_problem,
    target_transfer_probability,
    time_dependent_detection,
    to_json_array,
    unaided_eye_sensor,
    version_info,
)

#: The visibility algorithms, as evaluate() takes them.
ALGORITHMS = ("color", "false-color", "hazy")


def algorithms() -> list[str]:
    """The algorithm names evaluate() takes: color, false-color, hazy."""
    return list(ALGORITHMS)


def log_to_logger(logger: Optional[_logging.Logger] = None) -> Callable[[str, str], None]:
    """A ``Session(log=...)`` callable that hands each message to a :mod:`logging` logger.

    The library's levels map to DEBUG, INFO and WARNING; the default logger is ``synvis``.
    """
    target = logger if logger is not None else _logging.getLogger("synvis")
    levels = {"debug": _logging.DEBUG, "info": _logging.INFO, "warning": _logging.WARNING}

    def log(level: str, message: str) -> None:
        target.log(levels.get(level, _logging.INFO), "%s", message)

    return log


def log_to_stderr(verbose: bool = False) -> Callable[[str, str], None]:
    """A ``Session(log=...)`` callable that writes ``synvis: MESSAGE`` lines to stderr, as the
    command line does: info and warnings, and debug too where ``verbose``."""

    def log(level: str, message: str) -> None:
        if verbose or level != "debug":
            print(f"synvis: {message}", file=_sys.stderr)

    return log


__all__ = [
    "ALGORITHMS",
    "MAX_FAR_OVER_NEAR",
    "ApparentContrast",
    "BadInputError",
    "DetectionModel",
    "DetectionResult",
    "Entity",
    "Error",
    "Fog",
    "FrameResult",
    "GLError",
    "Image",
    "InternalError",
    "Light",
    "Material",
    "MeshData",
    "Object",
    "Observer",
    "PassImage",
    "PixelRect",
    "QueryResult",
    "Scene",
    "SceneLimits",
    "SensorPoint",
    "Session",
    "TargetResult",
    "TimingMs",
    "UnavailableError",
    "World",
    "__version__",
    "algorithms",
    "assess_detection",
    "assess_detections",
    "backends",
    "batch_line",
    "contexts",
    "default_scene",
    "depth_range_problem",
    "detection_draw",
    "draw_level",
    "eye_relative_model",
    "info",
    "load_scene",
    "log_to_logger",
    "log_to_stderr",
    "milliradians_per_pixel",
    "model_matrix",
    "model_view_projection",
    "parse_scene",
    "pass_image_background_color",
    "pass_image_id_color",
    "pass_image_other_color",
    "resolvable_cycles_per_mrad",
    "sensor_table_problem",
    "target_transfer_probability",
    "time_dependent_detection",
    "to_json_array",
    "unaided_eye_sensor",
    "version_info",
]
