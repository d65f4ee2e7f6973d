"""Per-net-step recordings of a trial: every neuron, sensor, motor, body pose, foot contact."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass
class Trace:
    """Arrays with one row per net step, preallocated for the whole trial."""

    time: np.ndarray
    sensors: np.ndarray
    motors: np.ndarray
    """The net's motor outputs (before motor noise)."""
    neurons: np.ndarray
    """Every neuron's output after the step, in ``net.neurons`` order."""
    body_position: np.ndarray
    body_orientation: np.ndarray
    foot_contacts: np.ndarray
    foot_readings: np.ndarray
    """Noise-free foot sensor readings."""
    sensor_labels: tuple[str, ...]
    motor_labels: tuple[str, ...]
    neuron_labels: tuple[str, ...]
    leg_labels: tuple[str, ...]
    stiffness: np.ndarray | None = None
    """With the VAAM layer (``sim.vaam``): the 12 learnt stiffnesses after each step, CTr
    R1..L3 then FTi R1..L3 (``stiffness_labels``); None without it."""
    foot_force: np.ndarray | None = None
    """With the VAAM layer: each foot's normal force scaled to [0, 1] as the learners use it."""
    predicted_force: np.ndarray | None = None
    """With the VAAM layer: the forward models' predicted foot force (eq. 10)."""
    vaam_stance: np.ndarray | None = None
    """With the VAAM layer: the legs it treats as in stance (TC command falling)."""
    fine_readings: np.ndarray | None = None
    """Noise-free foot readings after every physics step (physics steps x legs): what the
    stance detector counts steps from (:mod:`sim.stance`)."""
    fine_dt: float = 0.0
    """Seconds between rows of ``fine_readings`` (the physics step)."""

    @property
    def stiffness_labels(self) -> tuple[str, ...]:
        """Column names of :attr:`stiffness`: 'K:CR1' .. 'K:CL3', 'K:FR1' .. 'K:FL3'."""
        return tuple(f"K:{m}" for m in self.motor_labels[6:18])

    @classmethod
    def allocate(cls, world, compiled, steps: int) -> Trace:
        net = compiled.net
        n_legs = len(world.legs)
        vaam = getattr(world, "vaam", None) is not None
        return cls(
            time=np.zeros(steps),
            sensors=np.zeros((steps, world.n_sensors)),
            motors=np.zeros((steps, world.n_motors)),
            neurons=np.zeros((steps, len(net.neurons))),
            body_position=np.zeros((steps, 3)),
            body_orientation=np.zeros((steps, 4)),
            foot_contacts=np.zeros((steps, n_legs), dtype=bool),
            foot_readings=np.zeros((steps, n_legs)),
            sensor_labels=tuple(world.sensor_labels),
            motor_labels=tuple(world.motor_labels),
            neuron_labels=tuple(
                f"n{neuron.id}" + (f":{neuron.label}" if neuron.label else "")
                for neuron in net.neurons
            ),
            leg_labels=tuple(spec.label for spec in world.legs),
            stiffness=np.zeros((steps, 12)) if vaam else None,
            foot_force=np.zeros((steps, n_legs)) if vaam else None,
            predicted_force=np.zeros((steps, n_legs)) if vaam else None,
            vaam_stance=np.zeros((steps, n_legs), dtype=bool) if vaam else None,
        )

    def record(self, t: int, world, compiled, motors: np.ndarray) -> None:
        self.sensors[t] = world._sensors
        self.motors[t] = motors
        self.neurons[t] = compiled.outputs
        self.body_position[t] = world.body_position
        self.body_orientation[t] = world.body_orientation
        self.foot_contacts[t] = world.foot_contacts
        self.foot_readings[t] = world.foot_readings
        if self.stiffness is not None:
            layer = world.vaam
            self.stiffness[t] = layer.stiffness
            self.foot_force[t] = layer.force
            self.predicted_force[t] = layer.prediction
            self.vaam_stance[t] = layer.stance

    def trimmed(self, steps: int) -> Trace:
        """The first ``steps`` rows (a failed trial stops early)."""
        arrays = {
            name: getattr(self, name)[:steps]
            for name in (
                "time",
                "sensors",
                "motors",
                "neurons",
                "body_position",
                "body_orientation",
                "foot_contacts",
                "foot_readings",
            )
        }
        for name in ("stiffness", "foot_force", "predicted_force", "vaam_stance"):
            value = getattr(self, name)
            arrays[name] = None if value is None else value[:steps]
        return Trace(
            **arrays,
            fine_readings=self.fine_readings,
            fine_dt=self.fine_dt,
            sensor_labels=self.sensor_labels,
            motor_labels=self.motor_labels,
            neuron_labels=self.neuron_labels,
            leg_labels=self.leg_labels,
        )

    @property
    def columns(self) -> list[str]:
        return (
            [
                "step",
                "time",
                "body_x",
                "body_y",
                "body_z",
                "body_qx",
                "body_qy",
                "body_qz",
                "body_qw",
            ]
            + [f"sensor:{s}" for s in self.sensor_labels]
            + [f"motor:{m}" for m in self.motor_labels]
            + [f"neuron:{n}" for n in self.neuron_labels]
            + [f"contact:{leg}" for leg in self.leg_labels]
            + (list(self.stiffness_labels) if self.stiffness is not None else [])
        )

    def write_csv(self, path: str | Path) -> None:
        """One row per net step with the columns of :attr:`columns`."""
        rows = np.column_stack(
            [
                np.arange(len(self.time)),
                self.time,
                self.body_position,
                self.body_orientation,
                self.sensors,
                self.motors,
                self.neurons,
                self.foot_contacts.astype(float),
                *([self.stiffness] if self.stiffness is not None else []),
            ]
        )
        with open(path, "w", newline="", encoding="utf-8") as handle:
            writer = csv.writer(handle)
            writer.writerow(self.columns)
            for row in rows:
                writer.writerow([f"{v:.6g}" for v in row])
