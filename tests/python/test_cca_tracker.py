"""The cca_tracker Python module: the same numbers as cca-track (one face
from INIT.json or --init auto, two faces with --max-faces 2), several
streams fed NumPy frames, Python exceptions with the library's message, and
other threads running while it tracks. Needs CCA_SYNTH_EXE and CCA_TRACK_EXE
(set by ctest) and the Candide model where the locator finds it."""

import csv
import json
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import cca_tracker

FRAMES = 8


def synthesize(folder, seed):
    subprocess.run([os.environ["CCA_SYNTH_EXE"], "--out", str(folder), "--frames", str(FRAMES), "--seed", str(seed)],
                   check=True, capture_output=True)
    return folder


@pytest.fixture(scope="module")
def seq(tmp_path_factory):
    return synthesize(tmp_path_factory.mktemp("a") / "seq", 7)


@pytest.fixture(scope="module")
def other_seq(tmp_path_factory):
    return synthesize(tmp_path_factory.mktemp("b") / "seq", 9)


@pytest.fixture(scope="module")
def two_faces(tmp_path_factory):
    """Two crossing faces, small frames (cca-synth's crossing takes 100 frames; 40 are tracked)."""
    folder = tmp_path_factory.mktemp("two") / "seq"
    subprocess.run([os.environ["CCA_SYNTH_EXE"], "--out", str(folder), "--faces", "2", "--scenario", "cross",
                    "--frames", "100", "--width", "320", "--height", "240", "--face-px", "80", "--seed", "8"],
                   check=True, capture_output=True)
    return folder


def read_track_csv(path):
    """TRACK.csv (CONTRACT.md) as float32 arrays: its 9 significant digits give every float back exactly."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array(rows[1:], dtype=np.float64)
    column = {name: k for k, name in enumerate(header)}

    def cols(names):
        return values[:, [column[n] for n in names]].astype(np.float32)

    vertices = sum(1 for name in header if name.startswith("x_"))
    return {
        "header": header,
        "frame": values[:, column["frame"]].astype(np.int32),
        "success": values[:, column["success"]] == 1,
        "confidence": cols(["confidence"])[:, 0],
        "pose": cols(cca_tracker.POSE_NAMES),
        "animation": cols(cca_tracker.ANIMATION_UNITS),
        "vertices": np.stack([cols([f"x_{v}" for v in range(vertices)]), cols([f"y_{v}" for v in range(vertices)])],
                             axis=-1),
    }


def grey_frames(video):
    """The video decoded by ffmpeg on its own (as a caller who decodes would), as N x H x W uint8."""
    size = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries", "stream=width,height",
                           "-of", "csv=p=0", str(video)], check=True, capture_output=True, text=True).stdout
    width, height = (int(v) for v in size.strip().split(","))
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", str(video), "-f", "rawvideo", "-pix_fmt", "gray", "-"],
                         check=True, capture_output=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(-1, height, width)


def assert_same(got, expected, rows=slice(None)):
    for field in ("frame", "success", "confidence", "pose", "animation", "vertices"):
        np.testing.assert_array_equal(getattr(got, field), expected[field][rows], err_msg=field)


def test_track_video_gives_cca_tracks_numbers(seq, tmp_path):
    out = tmp_path / "track.csv"
    subprocess.run([os.environ["CCA_TRACK_EXE"], str(seq / "video.mp4"), "--init", str(seq / "init.json"),
                    "--out", str(out), "--backend", "cpu"], check=True, capture_output=True)
    expected = read_track_csv(out)
    assert len(expected["frame"]) == FRAMES
    names = [n for n in expected["header"] if not n.startswith(("x_", "y_"))]
    assert tuple(names[4:10]) == cca_tracker.POSE_NAMES and tuple(names[10:19]) == cca_tracker.ANIMATION_UNITS

    with open(seq / "init.json") as f:
        init_content = json.load(f)
    for init in (str(seq / "init.json"), seq / "init.json", init_content):
        got = cca_tracker.track_video(str(seq / "video.mp4"), init=init, backend="cpu")
        assert len(got) == FRAMES
        assert got.pose.shape == (FRAMES, 6) and got.animation.shape == (FRAMES, 9)
        assert got.vertices.shape == (FRAMES, 113, 2) and got.success.shape == (FRAMES,)
        assert got.pose.dtype == np.float32 and got.success.dtype == np.bool_
        assert got.backend.startswith("cpu") and got.fps > 0 and not got.ended_early
        assert got.loss == ["none"] * FRAMES
        assert_same(got, expected)

    first = cca_tracker.track_video(seq / "video.mp4", init=init_content, backend="cpu", max_frames=3)
    assert_same(first, expected, slice(0, 3))


def test_track_video_csv_is_cca_tracks_file(seq, tmp_path):
    out = tmp_path / "track.csv"
    subprocess.run([os.environ["CCA_TRACK_EXE"], str(seq / "video.mp4"), "--init", str(seq / "init.json"),
                    "--out", str(out), "--backend", "cpu", "--frames", "5"], check=True, capture_output=True)
    got = cca_tracker.track_video_csv(seq / "video.mp4", init=seq / "init.json", backend="cpu", max_frames=5)
    assert isinstance(got.text, bytes) and got.text == out.read_bytes()
    assert got.frames == 5 and got.lost == 0 and got.fps > 0 and not got.ended_early
    assert got.backend.startswith("cpu")
    # Damped steps reach the tracker as cca-track's --first-step/--step do, and change the track.
    damped = tmp_path / "damped.csv"
    subprocess.run([os.environ["CCA_TRACK_EXE"], str(seq / "video.mp4"), "--init", str(seq / "init.json"),
                    "--out", str(damped), "--backend", "cpu", "--frames", "5", "--first-step", "0.3", "--step", "0.3"],
                   check=True, capture_output=True)
    got = cca_tracker.track_video_csv(seq / "video.mp4", init=seq / "init.json", backend="cpu", max_frames=5,
                                      first_step=0.3, step=0.3)
    assert got.text == damped.read_bytes() != out.read_bytes()
    # The eyes' own step as cca-track's --eyes-step.
    eyes = tmp_path / "eyes.csv"
    subprocess.run([os.environ["CCA_TRACK_EXE"], str(seq / "video.mp4"), "--init", str(seq / "init.json"),
                    "--out", str(eyes), "--backend", "cpu", "--frames", "5", "--eyes-step", "1"],
                   check=True, capture_output=True)
    got = cca_tracker.track_video_csv(seq / "video.mp4", init=seq / "init.json", backend="cpu", max_frames=5,
                                      eyes_step=1.0)
    assert got.text == eyes.read_bytes() != out.read_bytes()
    # So do the refinement and the motion prediction (--refine-scale, --refine-from, --predict).
    paper = tmp_path / "paper.csv"
    subprocess.run([os.environ["CCA_TRACK_EXE"], str(seq / "video.mp4"), "--init", str(seq / "init.json"),
                    "--out", str(paper), "--backend", "cpu", "--frames", "5", "--refine-scale", "0.3",
                    "--refine-from", "1", "--predict", "0"], check=True, capture_output=True)
    got = cca_tracker.track_video_csv(seq / "video.mp4", init=seq / "init.json", backend="cpu", max_frames=5,
                                      refine_scale=0.3, refine_from=1, motion_prediction=0)
    assert got.text == paper.read_bytes() != out.read_bytes()
    # And the brightness rows and the animation units' refinement range
    # (--photometric-train, --refine-animation-scale).
    unlit = tmp_path / "unlit.csv"
    subprocess.run([os.environ["CCA_TRACK_EXE"], str(seq / "video.mp4"), "--init", str(seq / "init.json"),
                    "--out", str(unlit), "--backend", "cpu", "--frames", "5", "--photometric-train", "0",
                    "--refine-animation-scale", "0.3"], check=True, capture_output=True)
    got = cca_tracker.track_video_csv(seq / "video.mp4", init=seq / "init.json", backend="cpu", max_frames=5,
                                      brightness_rows=0, refine_animation_scale=0.3)
    assert got.text == unlit.read_bytes() != out.read_bytes()


def cca_track_csv(video, out, *flags):
    subprocess.run([os.environ["CCA_TRACK_EXE"], str(video), "--out", str(out), "--backend", "cpu", *flags],
                   check=True, capture_output=True)
    return out.read_bytes()


def test_track_video_csv_is_cca_tracks_file_with_auto_and_two_faces(seq, two_faces, tmp_path):
    # --init auto: one shape fitted over the first 25 frames (here all 8), as cca-track.
    expected = cca_track_csv(seq / "video.mp4", tmp_path / "auto.csv", "--init", "auto")
    got = cca_tracker.track_video_csv(seq / "video.mp4", init="auto", backend="cpu")
    assert got.text == expected and got.frames == FRAMES and got.rows == FRAMES and got.faces == 1
    # The start's pitch held by a prior, as cca-track's --init-pitch and --init-pitch-sigma.
    held = cca_track_csv(seq / "video.mp4", tmp_path / "pitch.csv", "--init", "auto", "--init-pitch", "8",
                         "--init-pitch-sigma", "0.2")
    got = cca_tracker.track_video_csv(seq / "video.mp4", init="auto", backend="cpu", init_pitch=8, init_pitch_sigma=0.2)
    assert got.text == held != expected

    expected = cca_track_csv(two_faces / "video.mp4", tmp_path / "two.csv", "--init", "auto", "--max-faces", "2",
                             "--detect-every", "5", "--frames", "40")
    got = cca_tracker.track_video_csv(two_faces / "video.mp4", init="auto", backend="cpu", max_faces=2,
                                      detect_every=5, max_frames=40)
    assert got.text == expected
    assert got.frames == 40 and got.faces == 2 and got.rows == 80
    track = cca_tracker.track_video(two_faces / "video.mp4", init="auto", backend="cpu", max_faces=2,
                                    detect_every=5, max_frames=40)
    assert sorted(set(track.face_id.tolist())) == [0, 1] and len(track) == 80
    assert_same(track, read_track_csv(tmp_path / "two.csv"))


def test_tracker_streams_fed_numpy_frames(seq, other_seq):
    a, b = grey_frames(seq / "video.mp4"), grey_frames(other_seq / "video.mp4")
    assert len(a) == len(b) == FRAMES
    with open(other_seq / "init.json") as f:
        init_b = json.load(f)
    model = cca_tracker.Model()
    assert model.vertex_count == 113 and model.triangles.shape[1] == 3

    both = cca_tracker.Tracker(model, backend="cpu")
    # Stream 0's frames as views with strided rows, into a wider array.
    padded = np.zeros((FRAMES, a.shape[1], a.shape[2] + 7), np.uint8)
    padded[:, :, :a.shape[2]] = a
    assert both.add_stream(padded[0, :, :a.shape[2]], init=seq / "init.json") == 0
    assert both.add_stream(b[0], init=init_b) == 1
    assert both.stream_count == 2
    start = both.latest()
    assert len(start) == 2 and list(start.frame) == [0, 0]

    alone_a = cca_tracker.Tracker(model, backend="cpu")
    alone_a.add_stream(a[0], init=str(seq / "init.json"))
    alone_b = cca_tracker.Tracker(model, backend="cpu")
    colour = lambda grey: np.repeat(grey[:, :, None], 3, axis=2)  # BGR with equal channels: the same grey
    alone_b.add_stream(colour(b[0]), init=init_b)

    truth = read_track_csv(seq / "truth.csv")
    for f in range(1, FRAMES):
        rows = both.track([padded[f, :, :a.shape[2]], b[f]])
        assert len(rows) == 2 and list(rows.frame) == [f, f]
        one_a, one_b = alone_a.track(a[f]), alone_b.track(colour(b[f]))
        for field in ("success", "confidence", "pose", "animation", "vertices"):
            np.testing.assert_array_equal(getattr(rows, field)[0], getattr(one_a, field)[0], err_msg=field)
            np.testing.assert_array_equal(getattr(rows, field)[1], getattr(one_b, field)[0], err_msg=field)
        assert rows.success.all()
        error_px = np.linalg.norm(rows.vertices[0] - truth["vertices"][f], axis=-1).mean()
        assert error_px < 3, f"frame {f}: stream 0 is {error_px:.2f} px from the truth"


def test_errors_are_python_exceptions_with_the_message(seq):
    video, init = seq / "video.mp4", seq / "init.json"
    assert issubclass(cca_tracker.Error, RuntimeError)
    with pytest.raises(cca_tracker.Error, match="does not exist"):
        cca_tracker.track_video(seq / "missing.mp4", init=init, backend="cpu")
    with pytest.raises(cca_tracker.Error, match="'pose.rx' must be a number"):
        cca_tracker.track_video(video, init={"pose": {"rx": "ten", "tz": 5}}, backend="cpu")
    with pytest.raises(cca_tracker.Error, match="cannot open INIT.json"):
        cca_tracker.track_video(video, init=seq / "missing.json", backend="cpu")
    with pytest.raises(cca_tracker.Error, match="not available"):
        cca_tracker.track_video(video, init=init, backend="metal")
    with pytest.raises(cca_tracker.Error, match=r"step must be in \(0, 1\]"):
        cca_tracker.Tracker(backend="cpu", step=0)
    with pytest.raises(cca_tracker.Error, match="does not exist"):
        cca_tracker.Model(seq / "no-such.wfm")
    with pytest.raises(TypeError, match="init must be"):
        cca_tracker.track_video(video, init=42)

    frames = grey_frames(video)
    tracker = cca_tracker.Tracker(backend="cpu")
    with pytest.raises(TypeError, match="uint8 is needed"):
        tracker.add_stream(frames[0].astype(np.float32), init=init)
    with pytest.raises(ValueError, match="H x W"):
        tracker.add_stream(frames[0].reshape(-1), init=init)
    tracker.add_stream(frames[0], init=init)
    with pytest.raises(cca_tracker.Error, match="2 frames given for 1 streams"):
        tracker.track([frames[1], frames[1]])
    with pytest.raises(cca_tracker.Error, match="the stream started on"):
        tracker.track(frames[1][:100, :100])
    assert list(tracker.track(frames[1]).frame) == [1]  # a refused frame changed nothing


def test_tracking_lets_other_threads_run(seq):
    done, result = threading.Event(), {}

    def work():
        # Several runs, so that the whole is long enough to tell (training alone takes ~60 ms).
        for _ in range(6):
            result["track"] = cca_tracker.track_video(seq / "video.mp4", init=seq / "init.json", backend="cpu")
        done.set()

    thread = threading.Thread(target=work)
    start = time.monotonic()
    ticks = [start]
    thread.start()
    while not done.is_set():
        time.sleep(0.005)
        ticks.append(time.monotonic())
    thread.join()
    elapsed = time.monotonic() - start
    assert len(result["track"]) == FRAMES
    # Held through training and tracking, the GIL would stop this loop for most of the run.
    assert elapsed > 0.2, "too short a run to tell"
    assert np.diff(ticks).max() < elapsed / 2, f"the main thread waited {np.diff(ticks).max():.2f} s of {elapsed:.2f} s"
