"""``ens3 replay``: run one trial of a net in a world and print its fitness terms."""

from __future__ import annotations

import argparse
import json

from evo.cli.args import (
    add_length_arguments,
    add_net_argument,
    add_world_argument,
    check_trial_options,
    net_and_world,
)
from nets.errors import InputError


def register(subparsers: argparse._SubParsersAction) -> None:
    replay = subparsers.add_parser("replay", help="run one trial of a net and print its fitness")
    add_net_argument(replay)
    add_world_argument(replay, physics=True)
    replay.add_argument(
        "--world-option",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="world setting, e.g. rail_clearance=-0.04 or ground=soft (repeatable)",
    )
    replay.add_argument(
        "--scenario",
        default="flat",
        help="scenario name or YAML file (default flat; see 'ens3 scenarios')",
    )
    add_length_arguments(replay, steps=1000)
    replay.add_argument("--seed", type=int, default=0, help="trial seed (default 0)")
    replay.add_argument(
        "--noise", type=float, default=0.02, help="sd of sensor and motor noise (default 0.02)"
    )
    replay.add_argument("--trace", metavar="CSV", help="write the per-step trace here")
    replay.add_argument("--gif", metavar="GIF", help="render frames headless into a GIF")
    replay.add_argument(
        "--video", metavar="FILE", help="render frames headless into an MP4 or a GIF (by suffix)"
    )
    replay.add_argument(
        "--size", metavar="WxH", help="frame size of --video and --gif (default 480x360)"
    )
    replay.add_argument(
        "--camera",
        help="camera of --video and --gif: follow (three-quarter, default), side or top",
    )
    replay.add_argument("--gui", action="store_true", help="show the pybullet window")
    replay.add_argument("--json", action="store_true", help="print one JSON object")
    replay.add_argument("--gait", metavar="PNG", help="write a footfall diagram here")
    replay.add_argument("--plot", metavar="PNG", help="plot every sensor, motor and neuron")
    replay.set_defaults(func=cmd_replay)


def cmd_replay(args: argparse.Namespace) -> int:
    from analysis._figure import check_gif_path, figure_format
    from scenarios import load_scenario
    from sim.executor import run_trial
    from sim.world import has_display, make_world, pybullet_world
    from sim.world_options import parse_world_options

    net, world_name = net_and_world(args)
    pybullet_world(world_name)
    check_trial_options(args)
    if args.gui and not has_display():
        raise InputError(
            "--gui needs a display and none was found (DISPLAY is not set); "
            "use --gif to render frames headless instead",
            key="--gui",
        )
    for figure in (args.gait, args.plot):
        if figure:
            figure_format(figure)
    if args.gif:
        check_gif_path(args.gif)
    recorder = _recorder(args)
    scenario = load_scenario(args.scenario)
    world = make_world(world_name, gui=args.gui, **parse_world_options(args.world_option))
    videos = _open_videos(args, recorder, world)
    on_step = recorder
    if args.gui:
        on_step = _realtime(world, recorder)
    try:
        result = run_trial(
            net,
            world,
            scenario,
            args.steps + args.warmup,
            args.seed,
            warmup=args.warmup,
            noise=args.noise,
            record=True,
            on_step=on_step,
        )
    except BaseException:
        for video in videos:
            video.abort()
        raise
    gait = _gait(result, args.gait)
    if args.trace:
        result.trace.write_csv(args.trace)
    if args.plot:
        from analysis.drawing import plot_traces

        plot_traces(result.trace, path=args.plot, title=f"{args.net} on {args.scenario}")
    for video in videos:
        video.close()
    world.close()
    if args.json:
        print(json.dumps(result.as_dict()))
        return 0
    _print_result(result, args)
    _print_gait(gait)
    for path in (args.trace, args.gif, args.video, args.gait, args.plot):
        if path:
            print(f"wrote {path}")
    return 0


def _recorder(args: argparse.Namespace):
    """The frame recorder --video and --gif ask for, its size and camera checked; None
    without either (then --size and --camera are refused: they would do nothing)."""
    from analysis.video import check_video_path
    from sim.render import FrameRecorder, check_camera, parse_size

    if not (args.video or args.gif):
        for flag, value in (("--size", args.size), ("--camera", args.camera)):
            if value is not None:
                raise InputError(f"{flag} sets the frames of --video or --gif; give one", key=flag)
        return None
    width, height = parse_size(args.size or "480x360")
    camera = check_camera(args.camera or "follow")
    if args.video:
        check_video_path(args.video, (width, height))
    return FrameRecorder(width=width, height=height, camera=camera)


def _open_videos(args: argparse.Namespace, recorder, world) -> list:
    """The files of --gif and --video, open for the recorder's frames (one every
    :func:`sim.render.frame_every` net steps of ``world``)."""
    if recorder is None:
        return []
    from analysis.video import VideoFile
    from sim.render import frame_every

    recorder.every = frame_every(world)
    fps = 1.0 / (world.options.time_step * world.physics_steps_per_net_step * recorder.every)
    size = (recorder.width, recorder.height)
    videos = [VideoFile(path, size, fps) for path in (args.gif, args.video) if path]
    recorder.sink = lambda frame: [video.append(frame) for video in videos]
    return videos


def _gait(result, footfall_png: str | None):
    """The trial's gait (counted steps, after the warm-up); optionally its footfall diagram,
    drawn from the stance the gait statistics count."""
    from analysis.gait import plot_footfall

    if footfall_png:
        title = f"footfall, {result.world} on {result.scenario.name}"
        labels = result.gait.legs
        dt = result.net_dt / max(1, round(result.net_dt / result.trace.fine_dt))
        plot_footfall(result.stance, labels, dt, footfall_png, title=title)
    return result.gait


def _print_gait(gait) -> None:
    def fmt(value):
        return "n/a" if value is None else f"{value:.2f}"

    steps = ", ".join(f"{leg} {f:.2f}" for leg, f in gait.step_frequency.items())
    duty = ", ".join(f"{leg} {d:.2f}" for leg, d in gait.duty_factor.items())
    print(f"  step frequency /s    {steps}")
    print(f"  duty factor          {duty}")
    if len(gait.legs) > 1:
        print(f"  tripod index         {fmt(gait.tripod_index)}")
        print(f"  wave index           {fmt(gait.wave_index)}")


def _realtime(world, recorder):
    import time

    def on_step(w, t):
        if recorder is not None:
            recorder(w, t)
        time.sleep(world.options.time_step * 10)

    return on_step


def _print_result(result, args: argparse.Namespace) -> None:
    status = f"FAILED ({result.failure})" if result.failed else "ok"
    print(
        f"{result.world} on {result.scenario.name}, "
        f"{max(0, result.steps_run - result.warmup)} of {args.steps} counted steps "
        f"(after {result.warmup} warm-up), seed {args.seed}: {status}"
    )
    for key, value in result.fitness_terms.items():
        print(f"  {key:<20} {value:.6g}")
    contacts = ", ".join(f"{leg} {frac:.2f}" for leg, frac in result.foot_contact_fraction.items())
    print(f"  foot contact         {contacts}")
