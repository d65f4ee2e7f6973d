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

    @classmethod
    def allocate(cls, world, compiled, steps: int) -> Trace:
        net = compiled.net
        n_legs = len(world.legs)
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
        )

    def record(self, t: int, world, compiled, motors: np.ndarray) -> None:
        self.sensors[t] = world._sensors
        self.motors[t] = motors
        self.neurons[t] = compiled.outputs
        self.body_position[t] = world.body_position
        self.body_orientation[t] = world.body_orientation
        self.foot_contacts[t] = world.foot_contacts
        self.foot_readings[t] = world.foot_readings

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
        return Trace(
            **arrays,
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
            ]
        )
        with open(path, "w", newline="", encoding="utf-8") as handle:
            writer = csv.writer(handle)
            writer.writerow(self.columns)
            for row in rows:
                writer.writerow([f"{v:.6g}" for v in row])
