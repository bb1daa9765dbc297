"""One video tracked where a Dask worker runs it: the task that
``python3 -m cca_tracker.distributed`` submits, one per video.

It lives in its own module so that the scheduler ships it by name (every
worker imports ``cca_tracker``), not pickled out of ``__main__``. It returns
plain Python values (picklable), the TRACK.csv as bytes; writing files is the
client's job, so a worker killed mid-task leaves nothing on disk.
"""

import os
import socket
import threading
import time

import cca_tracker

# The options track_video_csv takes besides the video and its start.
TRACK_OPTIONS = ("backend", "device", "detector", "relocate", "max_frames", "variant", "iterations", "alpha",
                 "first_step", "step", "eyes_step", "refine_scale", "refine_from", "refine_animation_scale",
                 "motion_prediction", "train_invariance", "brightness_rows", "max_faces", "detect_every",
                 "forget_after", "init_frames", "init_pitch", "init_pitch_sigma")

_models = {}  # model path ("" for the locator) -> Model, loaded once per worker process
_models_lock = threading.Lock()


def _model(path):
    with _models_lock:
        if path not in _models:
            _models[path] = cca_tracker.Model(path or None)
        return _models[path]


def _worker_name():
    """The Dask worker's address when run by one, else host:pid."""
    try:
        from distributed import get_worker

        return get_worker().address
    except (ImportError, ValueError):
        return f"{socket.gethostname()}:{os.getpid()}"


def track_one(video, init, model="", options=None):
    """Tracks `video` (an absolute path every worker can read) from `init`
    ("auto", an INIT.json path or its content as a dict). Returns a dict:
    csv (bytes, as cca-track writes them), frames, rows, faces, lost, wall_s,
    worker, host, backend, ended_early, end_message."""
    options = dict(options or {})
    unknown = set(options) - set(TRACK_OPTIONS)
    if unknown:
        raise ValueError(f"track_one: unknown options {sorted(unknown)}")
    start = time.monotonic()
    result = cca_tracker.track_video_csv(video, init=init, model=_model(model), **options)
    return {
        "csv": result.text,
        "frames": result.frames,
        "rows": result.rows,
        "faces": result.faces,
        "lost": result.lost,
        "wall_s": time.monotonic() - start,
        "worker": _worker_name(),
        "host": socket.gethostname(),
        "backend": result.backend,
        "ended_early": result.ended_early,
        "end_message": result.end_message,
    }
