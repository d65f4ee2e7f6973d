"""The Connector: six legs from three leg controllers and a coupling net (thesis 2.1.4).

Each leg net (fore, middle, hind: 4 sensors, 3 motors, any hidden neurons) carries two
*interface* hidden neurons, labelled ``iface-1`` and ``iface-2``, through which other
legs can reach it; :func:`with_interface` adds them when missing. Contralateral legs run
identical copies of one leg net (the hexapod world mirrors the left side's joints, so the
same net means the same movement on both sides).

The *coupling net* is an ordinary :class:`~nets.model.Net`: its 24 inputs are the legs'
sensors (``R1.TC-angle`` ... ``L3.foot``), its 12 outputs the legs' interface neurons
(``R1.iface-1`` ... ``L3.iface-2``), and each of its synapses input -> output becomes a
synapse from that sensor of one leg to that interface neuron of another leg. Being a Net,
it is evolved by the same operators as the legs. Mode ``ipsilateral`` allows only
neighbours on the same side (R1-R2, R2-R3, L1-L2, L2-L3); ``any`` allows any two legs.

The assembled hexapod net follows the hexapod world's layout: inputs 1..24 (per leg
three angles and the foot, leg after leg R1..L3), outputs 25..42 (per leg three motors),
hidden neurons from 43 on; every label is prefixed by its leg (``R2.swing-state``).
"""

from __future__ import annotations

from collections.abc import Iterable

from nets.edit import add_neuron, add_synapses
from nets.errors import InputError
from nets.interface import (
    HEXAPOD_LEG_TYPE,
    HEXAPOD_LEGS,
    LEG_MOTORS,
    LEG_SENSORS,
    LEG_TYPES,
    hexapod_motors,
    hexapod_sensors,
)
from nets.model import Net, Neuron, Synapse

INTERFACE_LABELS = ("iface-1", "iface-2")
COUPLING_MODES = ("ipsilateral", "any")
IPSILATERAL_NEIGHBOURS = frozenset(
    {
        ("R1", "R2"),
        ("R2", "R1"),
        ("R2", "R3"),
        ("R3", "R2"),
        ("L1", "L2"),
        ("L2", "L1"),
        ("L2", "L3"),
        ("L3", "L2"),
    }
)


def with_interface(leg_net: Net, *, protected: bool = True, wire: bool = False) -> Net:
    """The leg net with its two interface hidden neurons (added when missing).

    They are protected by default so evolution can wire them but never delete them. With
    ``wire`` a newly added interface neuron gets a zero-weight synapse to every motor and
    hidden neuron of the leg: the leg behaves exactly as before (an undriven interface
    neuron outputs 0 anyway), but weight mutation can now grow the path through which
    coupling acts, instead of waiting for synapse insertion to find it."""
    net = leg_net
    labels = {n.label for n in net.neurons}
    added = []
    for label in INTERFACE_LABELS:
        if label not in labels:
            net, neuron_id = add_neuron(net, label=label, protected=protected)
            added.append(neuron_id)
    if wire and added:
        targets = [n.id for n in net.neurons if n.role != "input" and n.id not in added]
        net = add_synapses(net, (Synapse(a, t, 0.0) for a in added for t in targets))
    return net


def interface_ids(leg_net: Net) -> tuple[int, ...]:
    """Ids of the interface neurons of a leg net (which must have them)."""
    return tuple(leg_net.neuron(label).id for label in INTERFACE_LABELS)


def check_leg_net(leg_net: Net, leg_type: str) -> None:
    """A leg net has exactly the rail world's 4 sensors and 3 motors."""
    n_in, n_out = len(leg_net.inputs), len(leg_net.outputs)
    if (n_in, n_out) != (len(LEG_SENSORS), len(LEG_MOTORS)):
        raise InputError(
            f"{leg_type} leg net {leg_net.name or ''!s}: has {n_in} inputs and {n_out} outputs, "
            f"a leg net needs {len(LEG_SENSORS)} inputs ({', '.join(LEG_SENSORS)}) and "
            f"{len(LEG_MOTORS)} outputs ({', '.join(LEG_MOTORS)})"
        )


def coupling_net(
    synapses: Iterable[tuple[str, str, float]] = (),
    *,
    name: str = "coupling",
    description: str = "",
) -> Net:
    """A coupling net from (``'R1.foot'``, ``'R2.iface-1'``, weight) triples."""
    sensors = hexapod_sensors()
    interfaces = tuple(f"{leg}.{label}" for leg in HEXAPOD_LEGS for label in INTERFACE_LABELS)
    neurons = [Neuron(i + 1, "input", label) for i, label in enumerate(sensors)]
    neurons += [Neuron(len(sensors) + i + 1, "output", label) for i, label in enumerate(interfaces)]
    net = Net(neurons=tuple(neurons), name=name, description=description)
    built = [Synapse(net.neuron(s).id, net.neuron(t).id, float(w)) for s, t, w in synapses]
    return Net(
        neurons=net.neurons,
        synapses=tuple(built),
        name=name,
        description=description,
        meta={"coupling": True},
    )


def _split(label: str, what: str) -> tuple[str, str]:
    leg, sep, name = label.partition(".")
    if not sep or leg not in HEXAPOD_LEGS:
        raise InputError(
            f"coupling net: {what} {label!r} does not name a leg; expected "
            f"'<leg>.<name>' with leg one of {', '.join(HEXAPOD_LEGS)}"
        )
    return leg, name


def coupling_links(coupling: Net, mode: str) -> list[tuple[str, str, str, str, float, int]]:
    """(source leg, sensor, target leg, interface, weight, delay) for each coupling synapse,
    checked against the coupling mode."""
    if mode not in COUPLING_MODES:
        raise InputError(
            f"unknown coupling mode {mode!r}; expected one of {', '.join(COUPLING_MODES)}"
        )
    links = []
    for syn in coupling.synapses:
        source, target = coupling.neuron(syn.source), coupling.neuron(syn.target)
        if source.role != "input" or target.role != "output":
            raise InputError(
                f"coupling net: synapse {syn.source} -> {syn.target} must go from a "
                f"sensor (input) to an interface neuron (output)"
            )
        source_leg, sensor = _split(source.label, "sensor")
        target_leg, interface = _split(target.label, "interface neuron")
        if sensor not in LEG_SENSORS:
            raise InputError(
                f"coupling net: {source.label!r} names no sensor; sensors are "
                f"{', '.join(LEG_SENSORS)}"
            )
        if interface not in INTERFACE_LABELS:
            raise InputError(
                f"coupling net: {target.label!r} names no interface neuron; "
                f"expected {' or '.join(INTERFACE_LABELS)}"
            )
        if source_leg == target_leg:
            raise InputError(
                f"coupling net: {source.label} -> {target.label} couples a leg to "
                "itself; coupling links different legs"
            )
        if mode == "ipsilateral" and (source_leg, target_leg) not in IPSILATERAL_NEIGHBOURS:
            raise InputError(
                f"coupling net: {source.label} -> {target.label} is not between "
                "ipsilateral neighbours (mode 'ipsilateral'); use --mode any"
            )
        links.append((source_leg, sensor, target_leg, interface, syn.weight, syn.delay))
    return links


def assemble(fore: Net, middle: Net, hind: Net, coupling: Net, mode: str = "ipsilateral") -> Net:
    """Merge three leg nets (copied to both sides) and a coupling net into a hexapod net."""
    legs_by_type = {}
    for leg_type, net in zip(LEG_TYPES, (fore, middle, hind), strict=True):
        check_leg_net(net, leg_type)
        legs_by_type[leg_type] = with_interface(net)
    links = coupling_links(coupling, mode)

    sensor_labels, motor_labels = hexapod_sensors(), hexapod_motors()
    next_hidden = len(sensor_labels) + len(motor_labels) + 1
    neurons: list[Neuron] = []
    synapses: list[Synapse] = []
    ids: dict[tuple[str, str], int] = {}  # (leg, label in leg net) -> merged id
    for leg_index, leg in enumerate(HEXAPOD_LEGS):
        net = legs_by_type[HEXAPOD_LEG_TYPE[leg]]
        mapping: dict[int, int] = {}
        for k, neuron in enumerate(net.inputs):
            mapping[neuron.id] = leg_index * len(LEG_SENSORS) + k + 1
        for k, neuron in enumerate(net.outputs):
            mapping[neuron.id] = len(sensor_labels) + leg_index * len(LEG_MOTORS) + k + 1
        for neuron in net.hidden:
            mapping[neuron.id] = next_hidden
            next_hidden += 1
        for neuron in net.neurons:
            label = f"{leg}.{neuron.label or neuron.id}"
            neurons.append(
                Neuron(
                    mapping[neuron.id],
                    neuron.role,
                    label,
                    neuron.bias,
                    neuron.transfer,
                    neuron.protected,
                )
            )
            if neuron.label:
                ids[(leg, neuron.label)] = mapping[neuron.id]
        for k, sensor in enumerate(LEG_SENSORS):
            ids[(leg, sensor)] = mapping[net.inputs[k].id]
        synapses += [
            Synapse(mapping[s.source], mapping[s.target], s.weight, s.delay, s.protected)
            for s in net.synapses
        ]
    for source_leg, sensor, target_leg, interface, weight, delay in links:
        synapses.append(
            Synapse(ids[(source_leg, sensor)], ids[(target_leg, interface)], weight, delay)
        )
    names = "/".join(n.name or "?" for n in (fore, middle, hind))
    return Net(
        neurons=tuple(neurons),
        synapses=tuple(synapses),
        name="hexapod",
        description=f"assembled from legs {names} and coupling {coupling.name or '?'} ({mode})",
        meta={
            "assembled": {
                "fore": fore.name,
                "middle": middle.name,
                "hind": hind.name,
                "coupling": coupling.name,
                "mode": mode,
            }
        },
    )
