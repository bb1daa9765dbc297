"""python3 -m cca_tracker.distributed on a real Dask cluster on loopback: a
scheduler and two workers started here, six synthetic videos (one of two
faces, all tracked with --max-faces 2), one worker killed (SIGKILL) while
it tracks. Every output must be byte for byte the
TRACK.csv cca-track writes for the same video and INIT.json, the killed
worker's video tracked again by the other, no temporary file left, and a
second run skip what is complete. Needs CCA_SYNTH_EXE and CCA_TRACK_EXE (set
by ctest), Debian's python3-distributed and the Candide model."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest

distributed = pytest.importorskip("distributed")

VIDEOS = 6
FRAMES = 40  # a few hundred ms of tracking each: time to see a task running and kill its worker
TWO_FACES = 5  # the video of two faces
PROG = [sys.executable, "-m", "cca_tracker.distributed"]


@pytest.fixture(scope="module")
def videos(tmp_path_factory):
    """(video, init.json, cca-track's TRACK.csv) for six seeds, videos named apart (seq<k>.mp4)."""
    root = tmp_path_factory.mktemp("videos")
    out = []
    for k in range(VIDEOS):
        folder = root / f"seq{k}"
        two = k == TWO_FACES
        size = ["--faces", "2", "--scenario", "still", "--width", "320", "--height", "240"] if two else \
            ["--width", "240", "--height", "192"]
        subprocess.run([os.environ["CCA_SYNTH_EXE"], "--out", str(folder), "--frames", str(FRAMES), "--seed",
                        str(20 + k), "--face-px", "80", *size], check=True, capture_output=True)
        if two:  # one INIT.json of both faces
            faces = [json.loads((folder / f"init_{face}.json").read_text()) for face in (0, 1)]
            (folder / "init.json").write_text(json.dumps({"faces": faces}))
        video = root / f"seq{k}.mp4"
        (folder / "video.mp4").rename(video)
        out.append((video, folder / "init.json", root / f"expected{k}.csv"))
    # One cca-track run for the six (its streams are tracked as they are alone).
    subprocess.run([os.environ["CCA_TRACK_EXE"], *[str(v) for v, _, _ in out], "--init", *[str(i) for _, i, _ in out],
                    "--out", *[str(e) for _, _, e in out], "--backend", "cpu", "--no-relocate", "--max-faces", "2"],
                   check=True, capture_output=True)
    return out


class Cluster:
    """A dask-scheduler and named dask-workers (no nanny, one thread) on 127.0.0.1."""

    def __init__(self, folder):
        self.folder = folder
        self.file = folder / "scheduler.json"
        self.processes, self.workers = [], {}
        self._start(["distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                     "--scheduler-file", str(self.file)], "scheduler")
        # The file appears before dask has written it whole: wait until it parses.
        deadline = time.monotonic() + 30
        while (address := self._address()) is None:
            assert time.monotonic() < deadline, "the scheduler did not start in 30 s"
            time.sleep(0.1)
        self.address = address

    def _address(self):
        try:
            return json.loads(self.file.read_text())["address"]
        except (FileNotFoundError, json.JSONDecodeError, KeyError):
            return None

    def _start(self, module_args, name):
        log = open(self.folder / f"{name}.log", "wb")
        process = subprocess.Popen([sys.executable, "-m", *module_args], stdout=log, stderr=subprocess.STDOUT)
        log.close()
        self.processes.append(process)
        return process

    def add_worker(self, name):
        self.workers[name] = self._start(["distributed.cli.dask_worker", "--scheduler-file", str(self.file), "--host",
                                          "127.0.0.1", "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name",
                                          name], name)

    def close(self):
        for process in reversed(self.processes):
            if process.poll() is None:
                process.terminate()
        for process in self.processes:
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


@pytest.fixture
def cluster(tmp_path):
    c = Cluster(tmp_path)
    yield c
    c.close()


@pytest.fixture
def client(cluster):
    """A client of the test's own, to watch the scheduler (closed before the cluster)."""
    c = distributed.Client(cluster.address, timeout="30s")
    yield c
    c.close()


def worker_addresses(client):
    """Worker name -> address, asked of the scheduler now."""
    return client.run_on_scheduler(lambda dask_scheduler: {w.name: a for a, w in dask_scheduler.workers.items()})


def kill_a_worker_while_it_tracks(client, cluster, run, name):
    """Waits until worker `name` is processing a video, lets it track a while,
    SIGKILLs it; returns (its name, its address, the keys it was running)."""
    names = {address: worker for worker, address in worker_addresses(client).items()}
    deadline = time.monotonic() + 40
    while time.monotonic() < deadline and run.poll() is None:
        for address, keys in client.processing().items():
            if keys and names.get(address) == name:
                time.sleep(0.02)  # into the task (model, training: 0.2 s and more), well before its end
                cluster.workers[name].send_signal(signal.SIGKILL)
                cluster.workers[name].wait()
                return name, address, sorted(keys)
        time.sleep(0.01)
    pytest.fail(f"worker {name} was never seen tracking a video")


def test_tracks_every_video_as_cca_track_does_though_a_worker_dies(videos, cluster, client, tmp_path):
    cluster.add_worker("doomed")
    cluster.add_worker("survivor")
    client.wait_for_workers(2, timeout=30)
    survivor = worker_addresses(client)["survivor"]
    out = tmp_path / "out"
    env = dict(os.environ, LP_NUM_THREADS="1")
    # --no-relocate (passed through as cca-track's): no detector to load when a frame is lost.
    command = PROG + ["--scheduler", cluster.address, "--out", str(out), "--backend", "cpu", "--no-relocate",
                      "--max-faces", "2", "--init", "{dir}/{stem}/init.json"]
    # The videos are seq<k>.mp4 beside their folders seq<k>/ with init.json; the template finds each one's.
    for video, init, _ in videos:
        assert init == video.parent / video.stem / "init.json"
    run = subprocess.Popen(command + [str(v) for v, _, _ in videos], env=env, stderr=subprocess.PIPE, text=True)
    killed, killed_address, killed_keys = kill_a_worker_while_it_tracks(client, cluster, run, "doomed")
    stderr = run.communicate(timeout=60)[1]
    assert run.returncode == 0, stderr
    assert "6/6 videos" in stderr and "frames/s" in stderr

    for video, _, expected in videos:
        got = out / f"{video.stem}.csv"
        assert got.read_bytes() == expected.read_bytes(), f"{got} differs from cca-track's {expected}"
    assert sorted(p.name for p in out.iterdir()) == sorted([f"seq{k}.csv" for k in range(VIDEOS)] + ["summary.json"])

    summary = json.loads((out / "summary.json").read_text())["videos"]
    assert sorted(summary) == [f"seq{k}" for k in range(VIDEOS)]
    for stem, entry in summary.items():
        assert entry["frames"] == FRAMES and entry["wall_s"] > 0, entry
        faces = 2 if stem == f"seq{TWO_FACES}" else 1
        assert entry["faces"] == faces and entry["rows"] == faces * FRAMES, entry
        assert entry["worker"] in (survivor, killed_address), entry
    # What the killed worker had was tracked again, by the survivor.
    rerun = [key.split("-")[2] for key in killed_keys]
    assert rerun and all(summary[stem]["worker"] == survivor for stem in rerun), (killed, killed_keys, summary)

    # A second run finds everything complete; --force tracks one again.
    before = {p.name: p.stat().st_mtime_ns for p in out.glob("*.csv")}
    again = subprocess.run(command + [str(v) for v, _, _ in videos], env=env, capture_output=True, text=True)
    assert again.returncode == 0 and "0 of 6 videos to track" in again.stderr, again.stderr
    assert before == {p.name: p.stat().st_mtime_ns for p in out.glob("*.csv")}
    (out / "seq2.csv").write_text("damaged\n")
    forced = subprocess.run(command + ["--force", str(videos[2][0])], env=env, capture_output=True, text=True)
    assert forced.returncode == 0, forced.stderr
    assert (out / "seq2.csv").read_bytes() == videos[2][2].read_bytes()
    assert sorted(json.loads((out / "summary.json").read_text())["videos"]) == [f"seq{k}" for k in range(VIDEOS)]


def test_bad_input_fails_with_one_line_and_writes_nothing(videos, tmp_path):
    out = tmp_path / "out"
    missing = subprocess.run(PROG + ["--local", "1", "--out", str(out), "--init", "auto", str(tmp_path / "none.mp4")],
                             capture_output=True, text=True)
    assert missing.returncode == 1 and "does not exist" in missing.stderr, missing.stderr
    video = str(videos[0][0])
    same_stem = subprocess.run(PROG + ["--local", "1", "--out", str(out), "--init", "auto", video, video],
                               capture_output=True, text=True)
    assert same_stem.returncode == 1 and "would both write seq0.csv" in same_stem.stderr, same_stem.stderr
    faces = subprocess.run(PROG + ["--local", "1", "--out", str(out), "--init", "auto", "--max-faces", "65", video],
                           capture_output=True, text=True)
    assert faces.returncode == 2 and "at most 64" in faces.stderr, faces.stderr
    assert not out.exists() or not any(out.iterdir())
