"""Monocular 3-D head pose and facial animation tracking (cca-tracker).

The linear CCA tracker of Ybanez Zepeda, Davoine and Charbit on the Candide-3
model. ``track_video`` tracks a whole file; ``Tracker`` takes NumPy frames
(H x W uint8 grey, or H x W x 3 BGR) for several streams at once. Results
come back as a ``Track`` of NumPy arrays, one row per frame (or per stream);
``track_video_csv`` gives a video's TRACK.csv, the bytes cca-track writes.
``python3 -m cca_tracker.distributed`` tracks many videos on a Dask cluster.
Failures raise ``cca_tracker.Error`` (a RuntimeError) with one clear line.
See docs/API.md.
"""

from ._core import (
    ANIMATION_UNITS,
    POSE_NAMES,
    Error,
    Model,
    Track,
    Tracker,
    VideoCsv,
    __version__,
    track_video,
    track_video_csv,
)

__all__ = ["ANIMATION_UNITS", "POSE_NAMES", "Error", "Model", "Track", "Tracker", "VideoCsv", "__version__", "track_video",
           "track_video_csv"]
