"""python3 -m cca_tracker.distributed: many videos tracked on a Dask cluster.

One task per video (cca_tracker.video_task.track_one) runs on a worker through
the Python module and sends back the video's TRACK.csv, the bytes cca-track
writes for that video and start. This process (the client) writes each one
atomically as DIR/<video stem>.csv and keeps DIR/summary.json (per video:
frames, lost frames, wall time, worker). The scheduler reruns the task of a
worker that dies mid-video elsewhere; since only the client writes, and only
finished results, nothing is written twice or half. docs/SCALING.md.
"""

import argparse
import json
import os
import sys
import tempfile
import time
import uuid
from pathlib import Path

PROG = "cca_tracker.distributed"
SUMMARY = "summary.json"


def _count(minimum):
    def parse(text):
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"{value} is less than {minimum}")
        return value

    return parse


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="python3 -m cca_tracker.distributed",
        description="Tracks many videos on a Dask cluster, one task per video, and writes DIR/<video stem>.csv "
        "(TRACK.csv, the bytes cca-track writes for the same video and --init) and DIR/summary.json.",
        epilog="Videos and INIT.json files must be readable at the same absolute paths on every worker (shared "
        "storage); outputs are written here, by this process. Videos whose output exists are skipped unless "
        "--force. Exit status: 0 all tracked, 1 a video failed (the others are written), 2 a video ended early "
        "(damaged; its rows up to the damage are written, as cca-track does). cca-track's options that make no sense "
        "for one task per video file are refused: --overlay and --out - (only TRACK.csv comes back from a worker), "
        "--camera, streams, image folders, --images-fps and --keep-up (inputs are video files), --profile (device "
        "timing of one process), --photometric-normalize/--photometric-stats/"
        "--photometric-augment, --regression-solver and the --init-*-sigma / --init-robust-rounds priors (tuning "
        "the library does not take). See docs/SCALING.md.")
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="a running dask-scheduler")
    where.add_argument("--local", type=_count(1), metavar="N",
                       help="start a local cluster of N worker processes (one thread each) for this run")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    p.add_argument("videos", nargs="+", metavar="VIDEO", help="the videos to track; their stems must differ")
    p.add_argument("--init", action="append", required=True, metavar="auto|INIT.json",
                   help="the start, as cca-track's --init: once for every video or once per video; {dir} and {stem} "
                   "in a path stand for the video's folder and stem (e.g. '{dir}/{stem}.json'); auto: detect the "
                   "faces in frame 0, each shape fitted over the first --init-frames frames, as cca-track")
    p.add_argument("--force", action="store_true", help="track again the videos whose output exists")
    p.add_argument("--backend", default="auto", choices=("auto", "cpu", "vulkan"), help="as cca-track (default auto)")
    p.add_argument("--device", default="", help="Vulkan device index or name part, as cca-track")
    p.add_argument("--detector", default="auto", choices=("auto", "dlib", "haar"), help="as cca-track")
    p.add_argument("--relocate", action=argparse.BooleanOptionalAction, default=True,
                   help="look for a lost face with the detector (default on), as cca-track")
    p.add_argument("--variant", type=int, default=3, choices=(1, 2, 3), help="stabilized face images, as cca-track")
    p.add_argument("--frames", type=_count(0), default=0, help="track at most this many frames per video (0: all)")
    p.add_argument("--model", default="", help="candide3.wfm on the workers (default: their model locator)")
    p.add_argument("--max-faces", type=_count(1), default=1,
                   help="faces tracked per video, each with its own face_id (default 1), as cca-track")
    p.add_argument("--detect-every", type=_count(1), default=10,
                   help="with --max-faces > 1: frames between searches for new faces (default 10), as cca-track")
    p.add_argument("--forget-after", type=_count(1), default=50,
                   help="with --max-faces > 1: lost frames before a face is ended (default 50), as cca-track")
    p.add_argument("--init-frames", type=_count(1), default=25,
                   help="--init auto fits each face's shape to the landmarks of this many first frames (default 25; "
                   "1: frame 0 alone), as cca-track")
    p.add_argument("--iterations", type=_count(1), default=5, help="iterations per stage and frame, as cca-track")
    p.add_argument("--alpha", type=float, default=0.99, help="reference update weight of eq. 11, as cca-track")
    p.add_argument("--train-invariance", action=argparse.BooleanOptionalAction, default=True,
                   help="train each stage to ignore the others' parameters (default on), as cca-track")
    p.add_argument("--photometric-train", type=_count(0), default=200, metavar="N",
                   help="training rows per stage that are changes of light (default 200; 0: none), as cca-track")
    args = p.parse_args(argv)
    if args.max_faces > 64:
        p.error(f"--max-faces {args.max_faces}: at most 64, as cca-track")
    if args.init_frames > 1000:
        p.error(f"--init-frames {args.init_frames}: at most 1000, as cca-track")
    if not 0 <= args.alpha <= 1:
        p.error(f"--alpha {args.alpha}: must be in [0, 1]")
    if len(args.init) not in (1, len(args.videos)):
        p.error(f"give one --init for every video ({len(args.videos)}) or one for all, not {len(args.init)}")
    return args


class Job:
    """One video: where it is read, where its output goes, its start."""

    def __init__(self, video, init, out_dir):
        self.video = video
        self.stem = video.stem
        self.output = out_dir / f"{self.stem}.csv"
        self.init = init


def plan_jobs(args, out_dir):
    """The videos as absolute paths with their starts; raises ValueError on a missing file or a repeated stem."""
    jobs, stems = [], {}
    for k, name in enumerate(args.videos):
        video = Path(os.path.abspath(name))  # not resolve(): a link's own name gives the stem
        if not video.is_file():
            raise ValueError(f"video '{name}' does not exist")
        if video.stem in stems:
            raise ValueError(f"videos '{stems[video.stem]}' and '{name}' would both write {video.stem}.csv")
        stems[video.stem] = name
        init = args.init[0] if len(args.init) == 1 else args.init[k]
        if init != "auto":
            init_path = Path(os.path.abspath(init.format(dir=video.parent, stem=video.stem)))
            if not init_path.is_file():
                raise ValueError(f"INIT.json '{init_path}' for video '{name}' does not exist")
            init = str(init_path)
        jobs.append(Job(video, init, out_dir))
    return jobs


def write_atomically(path, data):
    """Writes `data` (bytes) to a temporary file beside `path`, then renames it over `path`."""
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.tmp-", suffix=path.suffix)
    try:
        os.fchmod(handle, 0o666 & ~_umask())  # mkstemp's 0600 is not what a plain file gets
        with os.fdopen(handle, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def read_summary(path):
    """The per-video entries of an earlier run's summary.json (empty when there is none)."""
    if not path.exists():
        return {}
    try:
        with open(path) as f:
            return dict(json.load(f)["videos"])
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise ValueError(f"cannot read the earlier '{path}' ({e}); remove it to start a new one") from None


class Progress:
    """Videos done / total and tracked frames per second on standard error,
    redrawn in place on a terminal, a line at most every few seconds otherwise."""

    def __init__(self, total):
        self.total, self.done, self.frames = total, 0, 0
        self.start = self.last = time.monotonic()
        self.tty = sys.stderr.isatty()

    def add(self, frames):
        self.done += 1
        self.frames += frames
        now = time.monotonic()
        if self.done == self.total or now - self.last >= (0.25 if self.tty else 5.0):
            self.last = now
            seconds = now - self.start
            line = (f"{PROG}: {self.done}/{self.total} videos, {self.frames} frames, "
                    f"{self.frames / seconds if seconds > 0 else 0:.0f} frames/s")
            print(("\r" + line + "   ") if self.tty else line, end="" if self.tty else "\n", file=sys.stderr,
                  flush=True)

    def finish(self):
        if self.tty and self.done:
            print(file=sys.stderr)


def _worker_check():
    """Runs on every worker before the tasks (shipped by value): cca_tracker importable, and which."""
    import cca_tracker

    return cca_tracker.__version__


def run(args):
    out_dir = Path(os.path.abspath(args.out))
    jobs = plan_jobs(args, out_dir)  # bad input fails before Dask is even imported (seconds)
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise RuntimeError("Dask's distributed is not installed (Debian: apt-get install python3-distributed)") from None
    from cca_tracker.video_task import track_one

    out_dir.mkdir(parents=True, exist_ok=True)
    summary_path = out_dir / SUMMARY
    entries = read_summary(summary_path)
    todo = [j for j in jobs if args.force or not j.output.exists()]
    for j in jobs:
        if j not in todo:
            entries.setdefault(j.stem, {"video": str(j.video), "output": j.output.name, "skipped": True})
    print(f"{PROG}: {len(todo)} of {len(jobs)} videos to track" +
          (f" ({len(jobs) - len(todo)} already done; --force tracks them again)" if len(todo) < len(jobs) else ""),
          file=sys.stderr)
    if not todo:
        return 0

    options = {"backend": args.backend, "device": args.device, "detector": args.detector,
               "relocate": args.relocate, "max_frames": args.frames, "variant": args.variant,
               "iterations": args.iterations, "alpha": args.alpha, "train_invariance": args.train_invariance,
               "brightness_rows": args.photometric_train, "max_faces": args.max_faces,
               "detect_every": args.detect_every, "forget_after": args.forget_after, "init_frames": args.init_frames}
    cluster = LocalCluster(n_workers=args.local, threads_per_worker=1, processes=True,
                           dashboard_address=None) if args.local else None
    try:  # the summary is written whatever happens: it records what is on disk
        try:
            client = Client(cluster if cluster else args.scheduler, timeout="30s")
        except OSError as e:
            raise RuntimeError(f"cannot reach the Dask scheduler at {args.scheduler} ({e})") from None
        with client:
            try:
                versions = client.run(_worker_check)
            except Exception as e:  # any worker-side failure: say which and why
                raise RuntimeError(f"a worker cannot import cca_tracker ({type(e).__name__}: {e}); set PYTHONPATH "
                                   "on the workers to the package's folder") from None
            print(f"{PROG}: {len(versions)} workers at {client.scheduler.address}", file=sys.stderr)
            status = track_all(client, as_completed, track_one, todo, args.model, options, entries)
    finally:
        if cluster:
            cluster.close()
        write_atomically(summary_path, (json.dumps({"videos": entries}, indent=1, sort_keys=True) + "\n").encode())
    return status


def track_all(client, as_completed, track_one, jobs, model, options, entries):
    """Submits one task per job, writes each output as it comes; the exit status."""
    run_id = uuid.uuid4().hex[:8]  # keys of this run, apart from another client's on the same scheduler
    futures = {client.submit(track_one, str(j.video), j.init, model, options, key=f"cca-track-{j.stem}-{run_id}",
                             pure=False): j for j in jobs}
    progress = Progress(len(jobs))
    failed, ended_early = [], []
    try:
        for future in as_completed(futures):
            job = futures[future]
            if future.status == "error":
                error = future.exception()
                message = f"{type(error).__name__}: {error}" if not isinstance(error, RuntimeError) else str(error)
                failed.append(f"{job.video}: {message}")
                entries[job.stem] = {"video": str(job.video), "error": message}
                progress.add(0)
            else:
                result = future.result()
                write_atomically(job.output, result.pop("csv"))
                entries[job.stem] = {"video": str(job.video), "output": job.output.name, **result}
                if result["ended_early"]:
                    ended_early.append(f"{job.video}: {result['end_message']}; the {result['frames']} frames "
                                       f"before it are in {job.output}")
                progress.add(result["frames"])
            future.release()
    finally:
        progress.finish()
    for line in failed:
        print(f"{PROG}: error: {line}", file=sys.stderr)
    for line in ended_early:
        print(f"{PROG}: error: {line}", file=sys.stderr)
    print(f"{PROG}: {len(jobs) - len(failed)} of {len(jobs)} videos written", file=sys.stderr)
    return 1 if failed else 2 if ended_early else 0


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        return run(args)
    except (ValueError, RuntimeError, OSError) as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted; the outputs written so far are complete", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
