"""``ens3 assemble``: a hexapod net from three leg nets and a coupling net."""

from __future__ import annotations

import argparse

from nets.netfile import save_net
from nets.resolve import resolve_net


def register(subparsers: argparse._SubParsersAction) -> None:
    assemble = subparsers.add_parser(
        "assemble", help="build a hexapod net from fore, middle, hind leg nets and a coupling net"
    )
    for leg in ("fore", "middle", "hind", "coupling"):
        assemble.add_argument(leg, metavar=leg.upper(), help="net file or seed:NAME")
    assemble.add_argument("--mode", default="ipsilateral", help="ipsilateral (default) or any")
    assemble.add_argument("--out", required=True, help="output YAML file for the hexapod net")
    assemble.set_defaults(func=cmd_assemble)


def cmd_assemble(args: argparse.Namespace) -> int:
    from nets.connector import assemble

    legs = [resolve_net(ref) for ref in (args.fore, args.middle, args.hind, args.coupling)]
    net = assemble(*legs, mode=args.mode)
    path = save_net(net, args.out)
    hidden, synapses = net.size
    print(
        f"wrote {path}: {len(net.inputs)} inputs, {len(net.outputs)} outputs, "
        f"{hidden} hidden neurons, {synapses} synapses"
    )
    return 0
