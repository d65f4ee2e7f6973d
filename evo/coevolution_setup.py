"""What a co-evolution checks before it writes anything, and the coupling net's synapse rule.

:func:`resolve_populations` turns the ``coevolution`` section of a validated config into
the seed nets of the four populations: leg nets (the rail leg's 4 sensors and 3 motors)
get their two protected interface neurons (:func:`nets.connector.with_interface`), newly
added ones wired to the leg's motor and hidden neurons with weight 0, so leg evolution
can grow the paths through which the coupling net acts; coupling
nets must have the connector's 24 sensor inputs and 12 interface outputs and only
synapses the coupling mode allows. Every problem is one :class:`~nets.errors.InputError`
naming the file and key.

:func:`coupling_rule` is the :data:`~evo.variation.SynapseRule` of the coupling
population: sensor -> interface synapses between two legs the mode allows, nothing
else (so no hidden neurons either).
"""

from __future__ import annotations

from pathlib import Path

from evo.config import RunConfig
from evo.seed_refs import check_net_exists, config_entry, resolve_refs
from evo.variation import SynapseRule
from nets import Net, resolve_net
from nets.connector import (
    INTERFACE_LABELS,
    IPSILATERAL_NEIGHBOURS,
    coupling_links,
    coupling_net,
    with_interface,
)
from nets.errors import InputError
from nets.interface import HEXAPOD_LEGS, hexapod_motors, hexapod_sensors
from nets.worlds import interface_for

LEG_POPULATIONS = ("fore", "middle", "hind")
POPULATIONS = (*LEG_POPULATIONS, "coupling")
"""The four populations, in the order of :func:`nets.connector.assemble`'s arguments."""
LEG_WORLD = "rail"
"""Leg nets are rail-leg nets: seeds with a ``world`` parameter are built for it."""


def resolve_populations(config: RunConfig, *, file: str | Path) -> dict[str, list[Net]]:
    """The seed nets of each population, checked (InputError naming ``coevolution.<key>``)."""
    section = config.coevolution
    check_hexapod_world(config, file=file)
    if config.seeds != RunConfig().seeds:
        raise InputError(
            "a co-evolution takes its seed nets from coevolution.fore, .middle, .hind and "
            ".coupling; remove the top-level 'seeds'",
            file=file,
            key="seeds",
        )
    for name in POPULATIONS:
        if not getattr(section, name):
            raise InputError(
                f"a co-evolution needs seed nets for all four populations "
                f"({', '.join(POPULATIONS)}); {name} has none",
                file=file,
                key=f"coevolution.{name}",
            )
    populations = {
        name: [
            with_interface(net, wire=True)
            for net in resolve_refs(
                getattr(section, name), world=LEG_WORLD, key=f"coevolution.{name}", file=file
            )
        ]
        for name in LEG_POPULATIONS
    }
    populations["coupling"] = [
        check_coupling(ref.net, dict(ref.params), config.coevolution.coupling_mode, file, index)
        for index, ref in enumerate(section.coupling)
    ]
    return populations


def check_hexapod_world(config: RunConfig, *, file: str | Path) -> None:
    """The world must take hexapod nets (what the connector assembles)."""
    sensors, motors = interface_for(config.world)
    if (sensors, motors) != (hexapod_sensors(), hexapod_motors()):
        raise InputError(
            f"a co-evolution assembles hexapod nets; world {config.world!r} does not take "
            "them (use hexapod, or none:hexapod without physics)",
            file=file,
            key="world",
        )


def check_coupling(ref: str, params: dict, mode: str, file: str | Path, index: int) -> Net:
    """Load one coupling seed net and check its layout and synapses against ``mode``."""
    key = f"coevolution.coupling[{index}]"
    with config_entry(file, key):
        check_net_exists(ref)
        net = resolve_net(ref, params)
        layout = coupling_net()
        expected = [(n.role, n.label) for n in layout.neurons]
        if [(n.role, n.label) for n in net.inputs + net.outputs] != expected or net.hidden:
            raise InputError(
                f"{ref} is no coupling net: expected {len(layout.inputs)} inputs "
                f"({layout.inputs[0].label} .. {layout.inputs[-1].label}), "
                f"{len(layout.outputs)} outputs ({layout.outputs[0].label} .. "
                f"{layout.outputs[-1].label}) and no hidden neurons"
            )
        coupling_links(net, mode)
    return net


def coupling_rule(mode: str) -> SynapseRule:
    """Which synapses variation may add to a coupling net under coupling ``mode``."""
    interfaces = set(INTERFACE_LABELS)

    def allowed(source, target) -> bool:  # noqa: ANN001 - nets.Neuron, see SynapseRule
        if source.role != "input" or target.role != "output":
            return False
        source_leg, _, _ = (source.label or "").partition(".")
        target_leg, _, interface = (target.label or "").partition(".")
        if source_leg not in HEXAPOD_LEGS or interface not in interfaces:
            return False
        if source_leg == target_leg:
            return False
        return mode == "any" or (source_leg, target_leg) in IPSILATERAL_NEIGHBOURS

    return allowed
