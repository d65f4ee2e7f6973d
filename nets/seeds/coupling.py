"""Coupling seeds for the Connector: none, and a hand-made ipsilateral coupling."""

from __future__ import annotations

from nets.connector import coupling_net
from nets.model import Net


def coupling_none() -> Net:
    """No coupling synapses: six independent legs."""
    return coupling_net(name="coupling-none", description="no coupling synapses")


def coupling_ipsilateral(weight: float = 1.0) -> Net:
    """Each leg's foot contact reaches its ipsilateral neighbours: the anterior neighbour's
    contact drives ``iface-1`` of the leg behind, the posterior neighbour's contact drives
    ``iface-2`` of the leg in front (what a leg makes of it is up to its own net)."""
    links = []
    for side in ("R", "L"):
        for front, back in ((1, 2), (2, 3)):
            links.append((f"{side}{front}.foot", f"{side}{back}.iface-1", weight))
            links.append((f"{side}{back}.foot", f"{side}{front}.iface-2", weight))
    return coupling_net(
        links,
        name="coupling-ipsilateral",
        description="foot contact to the ipsilateral neighbours' interface neurons",
    )
