"""The ccatrack GStreamer element in gst-launch-1.0 pipelines: its JSON lines
carry the numbers cca-track writes for the same video and INIT.json (to the
CSV's printed precision), and with max-faces=2 on a video of two faces the
rows of both, with their face ids, that cca-track --max-faces 2 writes; two
branches of one pipeline are two sources of one shared tracker and each
still gets cca-track's numbers, the luma plane of
I420 and NV12 gives them too, and bad settings fail with one clear line
and no file. The videos are cca-synth's, re-encoded as raw grey AVI so that
GStreamer and cca-track (FFmpeg) decode the same pixels. Needs GST_LAUNCH,
GST_PLUGIN_PATH, FFMPEG, CCA_SYNTH_EXE and CCA_TRACK_EXE (set by ctest)."""

import csv
import json
import os
import subprocess

import pytest


def synthesize(folder, seed, frames, size=("240", "192"), *more):
    """(raw grey video, init.json) of a cca-synth sequence."""
    subprocess.run([os.environ["CCA_SYNTH_EXE"], "--out", str(folder), "--frames", str(frames), "--seed", str(seed),
                    "--width", size[0], "--height", size[1], "--face-px", "80", *more], check=True, capture_output=True)
    raw = folder / "grey.avi"
    subprocess.run([os.environ["FFMPEG"], "-v", "error", "-i", str(folder / "video.mp4"), "-c:v", "rawvideo",
                    "-pix_fmt", "gray", "-vtag", "Y800", str(raw)], check=True)
    return raw, folder / "init.json"


def cca_track(video, init, out, *more):
    subprocess.run([os.environ["CCA_TRACK_EXE"], str(video), "--init", str(init), "--out", str(out), "--backend", "cpu",
                    *more], check=True, capture_output=True)
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    return [dict(zip(rows[0], row)) for row in rows[1:]]


@pytest.fixture(scope="module")
def seqs(tmp_path_factory):
    root = tmp_path_factory.mktemp("seqs")
    out = []
    for k, frames in enumerate((24, 16)):
        video, init = synthesize(root / f"seq{k}", 30 + k, frames)
        out.append((video, init, cca_track(video, init, root / f"expected{k}.csv")))
    return out


def branch(video, init, out, caps="", extra=""):
    return (f"filesrc location={video} ! decodebin ! videoconvert ! {caps + ' ! ' if caps else ''}"
            f"ccatrack init={init} location={out} backend=cpu {extra} ! fakesink")


def launch(description, env_extra=None):
    env = dict(os.environ, **(env_extra or {}))
    return subprocess.run([os.environ["GST_LAUNCH"], "-q", *description.split()], capture_output=True, text=True,
                          env=env, timeout=120)


def read_lines(path):
    with open(path) as f:
        return [json.loads(line) for line in f]


def f32(text):
    import struct
    return struct.unpack("f", struct.pack("f", float(text)))[0]


def assert_same_numbers(lines, expected):
    """Every JSON line against its TRACK.csv row: floats equal as the CSV prints them."""
    assert len(lines) == len(expected)
    for line, row in zip(lines, expected):
        assert line["frame"] == int(row["frame"]) and line["face_id"] == int(row["face_id"])
        assert line["success"] == int(row["success"])
        assert abs(line["timestamp"] - float(row["timestamp"])) < 1e-6
        for name, value in row.items():
            if name.startswith(("x_", "y_")):
                got = line[name[0]][int(name[2:])]
            elif name in ("frame", "timestamp", "success", "face_id"):
                continue
            else:
                got = line[name]
            assert f32(got) == f32(value), f"frame {row['frame']} {name}: {got} against cca-track's {value}"


def test_one_branch_gives_cca_tracks_numbers(seqs, tmp_path):
    video, init, expected = seqs[0]
    out = tmp_path / "track.jsonl"
    run = launch(branch(video, init, out))
    assert run.returncode == 0, run.stderr
    lines = read_lines(out)
    assert_same_numbers(lines, expected)
    assert list(lines[0]) == ["frame", "face_id", "timestamp", "success", "confidence", "pose_Rx", "pose_Ry", "pose_Rz",
                              "pose_Tx", "pose_Ty", "pose_Tz", "upper_lip_raiser", "jaw_drop", "mouth_stretch",
                              "lip_corner_depressor", "brow_lowerer", "outer_brow_raiser", "eyes_closed",
                              "yaw_left_eyeball", "yaw_right_eyeball", "x", "y"]
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")], "a temporary file was left"


def test_two_branches_share_one_tracker_and_each_gets_its_numbers(seqs, tmp_path):
    # A long batch-timeout: the streams always wait for each other, so the
    # numbers cannot depend on how the two decoders are scheduled.
    outs = [tmp_path / "a.jsonl", tmp_path / "b.jsonl"]
    description = " ".join(branch(video, init, out, extra="batch-timeout=30000")
                           for (video, init, _), out in zip(seqs, outs))
    run = launch(description, {"GST_DEBUG": "ccatrack:4", "GST_DEBUG_NO_COLOR": "1"})
    assert run.returncode == 0, run.stderr
    # One tracker: the second element to start is its stream 1.
    assert "source 0 of the shared tracker" in run.stderr and "source 1 of the shared tracker" in run.stderr
    for (_, _, expected), out in zip(seqs, outs):
        assert_same_numbers(read_lines(out), expected)  # the shorter one ends first; the other goes on


def test_two_faces_give_cca_tracks_rows_with_their_ids(tmp_path):
    # Both faces of frame 0 found by the detector, each fitted on that frame
    # (the element starts on its first frame alone: cca-track --init-frames 1).
    video, _ = synthesize(tmp_path / "two", 41, 30, ("320", "240"), "--faces", "2", "--scenario", "still")
    expected = cca_track(video, "auto", tmp_path / "expected.csv", "--max-faces", "2", "--detect-every", "5",
                         "--init-frames", "1")
    assert {row["face_id"] for row in expected} == {"0", "1"}
    out = tmp_path / "track.jsonl"
    run = launch(branch(video, "auto", out, extra="max-faces=2 detect-every=5"))
    assert run.returncode == 0, run.stderr
    assert_same_numbers(read_lines(out), expected)


@pytest.mark.parametrize("luma_format", ["I420", "NV12"])
def test_luma_plane_of_yuv_gives_cca_tracks_numbers(seqs, tmp_path, luma_format):
    # Full-range YUV (JPEG's colorimetry): the Y plane is the grey video's
    # pixels, read in place from plane 0 with its stride. (Video-range Y is
    # expanded first: luma_test.)
    video, init, expected = seqs[0]
    out = tmp_path / "track.jsonl"
    run = launch(branch(video, init, out, caps=f"video/x-raw,format={luma_format},colorimetry=(string)1:4:0:0"))
    assert run.returncode == 0, run.stderr
    assert_same_numbers(read_lines(out), expected)


def test_bad_settings_fail_with_one_line_and_no_file(seqs, tmp_path):
    video, init, _ = seqs[0]
    out = tmp_path / "none.jsonl"
    two = tmp_path / "two.json"  # an INIT.json of two faces, for max-faces=1
    with open(init) as f:
        face = json.load(f)
    two.write_text(json.dumps({"faces": [face, face]}))
    for bad_init, message in ((two, "more than --max-faces 1"), (tmp_path / "missing.json", "cannot open INIT.json")):
        run = launch(branch(video, bad_init, out))
        assert run.returncode != 0 and message in run.stderr, run.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["two.json"]
