"""Seed references of a config (``seed:NAME`` with parameters, or net files) as nets."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

from evo.config import SeedRef
from nets import Net, resolve_net
from nets.edit import set_protected
from nets.errors import InputError
from nets.resolve import SEED_PREFIX
from nets.seeds import seed_spec
from nets.worlds import interface_for, seed_world


def resolve_refs(refs: Sequence[SeedRef], *, world: str, key: str, file: str | Path) -> list[Net]:
    """Build or load the nets ``refs`` name (a seed's ``world`` parameter defaults to
    ``world``) and check each has ``world``'s sensors and motors; errors name ``key[i]``."""
    sensors, motors = interface_for(world)
    nets = []
    for index, ref in enumerate(refs):
        where = f"{key}[{index}]"
        params = dict(ref.params)
        with config_entry(file, where):
            if ref.net.startswith(SEED_PREFIX):
                spec = seed_spec(ref.net[len(SEED_PREFIX) :])
                if "world" in spec.defaults and "world" not in params:
                    params["world"] = seed_world(world)
            check_net_exists(ref.net)
            net = resolve_net(ref.net, params)
        if len(net.inputs) != len(sensors) or len(net.outputs) != len(motors):
            raise InputError(
                f"{ref} has {len(net.inputs)} inputs and {len(net.outputs)} outputs; the "
                f"{world!r} world needs {len(sensors)} and {len(motors)}",
                file=file,
                key=where,
            )
        nets.append(set_protected(net) if ref.frozen else net)
    return nets


@contextmanager
def config_entry(file: str | Path, key: str) -> Iterator[None]:
    """Place the errors of a config's net entry: one that names no file of its own (a
    seed's parameter, a net file that is missing) at the config's ``file`` and ``key``,
    one inside a net file where it is."""
    try:
        yield
    except InputError as err:
        raise InputError(
            err.message,
            file=err.file or file,
            line=err.line,
            key=key if err.file is None else err.key,
        ) from None


def check_net_exists(ref: str) -> None:
    """A NET that is no ``seed:NAME`` must be an existing net file."""
    if not ref.startswith(SEED_PREFIX) and not Path(ref).exists():
        raise InputError(f"net file {ref} not found; expected a net file or seed:NAME")
