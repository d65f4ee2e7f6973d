"""``ens3 replay --video``: MP4 and GIF files of the size asked, every camera framing the
whole robot of every body, one clear error for bad input."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

from analysis.video import check_video_path
from evo.cli import main
from nets import InputError, load_net, seed_net
from sim.executor import run_trial
from sim.render import CAMERAS, FrameRecorder
from sim.world import make_world

ROOT = Path(__file__).parents[1]
REPLAY = ("replay", "seed:stick-insect", "--world", "rail:hind", "--steps", "10", "--warmup", "2")


@pytest.mark.parametrize(("name", "plugin"), [("walk.mp4", "FFMPEG"), ("walk.gif", "pillow")])
def test_video_is_a_readable_file_with_a_frame_per_net_step_at_the_size_asked(
    cli, tmp_path, name, plugin
):
    video = tmp_path / name
    result = cli(*REPLAY, "--video", str(video), "--size", "160x120", "--camera", "side")
    assert result.returncode == 0, result.stderr
    assert f"wrote {video}" in result.stdout
    frames = iio.imread(video, plugin=plugin)
    assert frames.shape[0] == 12  # rail:hind nets run at 10 Hz: a frame per net step
    assert frames.shape[1:3] == (120, 160)
    assert frames[0].std() > 10  # a picture, not a blank frame
    assert list(tmp_path.iterdir()) == [video]  # no partial file left behind
    assert video.stat().st_mode & 0o777 == 0o666 & ~current_umask()


def current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def robot_pixels(frame: np.ndarray) -> np.ndarray:
    """Where the frame shows the painted robot: its orange body or its dark legs."""
    red, blue = frame[..., 0].astype(int), frame[..., 2].astype(int)
    return ((red > 150) & (blue < 90)) | (frame.max(axis=2) < 110)


WALKERS = {
    "rail:hind": lambda: seed_net("stick-insect"),
    "hexapod": lambda: load_net(ROOT / "configs/nets/hexapod_pipeline.yaml"),
    "hexapod:amos": lambda: seed_net("amos-mnn", mi=0.18, world="hexapod:amos"),
}


@pytest.mark.parametrize("world_name", WALKERS)
def test_every_camera_keeps_the_whole_walking_robot_inside_the_picture(world_name):
    world = make_world(world_name)
    net = WALKERS[world_name]()
    for camera in CAMERAS:
        recorder = FrameRecorder(width=160, height=120, every=10, camera=camera)
        run_trial(net, world, "flat", 60, 0, on_step=recorder)
        for frame in recorder.frames:
            robot = robot_pixels(frame)
            edges = np.concatenate([robot[:2].ravel(), robot[-2:].ravel()])
            edges = np.concatenate([edges, robot[:, :2].ravel(), robot[:, -2:].ravel()])
            assert not edges.any(), f"{world_name} {camera}: the robot touches the edge"
            assert robot.mean() > 0.02, f"{world_name} {camera}: the robot is a speck"
    world.close()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("--video", "v.mp4", "--size", "640"), "expected WIDTHxHEIGHT"),
        (("--video", "v.mp4", "--size", "8x9000"), "16 to 4096 pixels"),
        (("--video", "v.mp4", "--size", "161x120"), "even width and height"),
        (("--video", "v.mp4", "--camera", "front"), "unknown camera 'front'"),
        (("--video", "v.avi"), "expected .mp4 or .gif"),
        (("--gif", "v.gif", "--camera", "bird"), "unknown camera 'bird'"),
        (
            (
                "--size",
                "320x240",
            ),
            "--size sets the frames of --video or --gif",
        ),
    ],
)
def test_bad_video_options_stop_with_one_line_and_write_nothing(cli, tmp_path, args, message):
    result = cli(*REPLAY, *args, cwd=tmp_path)
    assert result.returncode == 2
    assert message in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


def test_mp4_without_the_video_extra_names_the_extra(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)  # import fails as if missing
    with pytest.raises(InputError, match=r"ens3\[video\]"):
        check_video_path(tmp_path / "v.mp4", (320, 240))
    assert main([*REPLAY, "--video", str(tmp_path / "v.mp4")]) == 2
    assert "video extra" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []
