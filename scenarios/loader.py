"""Reading scenario YAML files (shipped under ``scenarios/library`` or any path).

A scenario file::

    name: gap
    description: A gap across the path.
    figure: Fig. 14 (6)
    friction: 1.0                 # optional, may be a distribution
    features:
      - type: gap
        x: {mean: 0.04, sd: 0.005}
        width: {choices: [0.03, 0.04], p: [0.5, 0.5]}

Any parameter may be a number, ``{mean, sd}``, ``{uniform: [low, high]}`` or
``{choices: [...], p: [...]}`` (``p`` optional, equal by default).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from nets.errors import InputError
from nets.files import library_names, library_path
from nets.yamlio import line_of, load_yaml, suggest
from scenarios.model import (
    FEATURE_PARAMS,
    MAX_ROUGH_CELLS,
    OPTIONAL_PARAMS,
    PARAM_RANGES,
    Choice,
    Feature,
    Normal,
    Param,
    Scenario,
    Uniform,
    param_range,
)

LIBRARY = Path(__file__).with_name("library")
_TOP_KEYS = ("name", "description", "figure", "friction", "features")


def list_scenarios() -> list[str]:
    """Names of the shipped scenarios, sorted."""
    return library_names(LIBRARY)


def scenario_path(name_or_path: str | Path) -> Path:
    """The file of a shipped scenario name, or the path itself if it names a file."""
    return library_path(LIBRARY, name_or_path, "scenario")


_CACHE: dict[Path, Scenario] = {}


def load_scenario(name_or_path: str | Path | Scenario) -> Scenario:
    """A :class:`Scenario` from a shipped name or a YAML path (a Scenario passes through)."""
    if isinstance(name_or_path, Scenario):
        return name_or_path
    path = scenario_path(name_or_path).resolve()
    if path not in _CACHE:
        _CACHE[path] = parse_scenario(load_yaml(path), path)
    return _CACHE[path]


def load_scenarios(names: str | Path | Scenario | list) -> list[Scenario]:
    """One scenario or a list of them, in order (a list runs consecutively in one evaluation)."""
    if isinstance(names, (list, tuple)):
        return [load_scenario(name) for name in names]
    return [load_scenario(names)]


def parse_scenario(data: Any, file: Path | str = "<scenario>") -> Scenario:
    """Validate YAML data into a :class:`Scenario`; mistakes name file, key and line."""
    if not isinstance(data, dict):
        raise InputError("a scenario file must be a mapping", file=file)
    for key in data:
        if key not in _TOP_KEYS:
            raise _unknown("unknown key", key, _TOP_KEYS, file, line_of(data, key), str(key))
    features_data = data.get("features", [])
    if features_data is None:
        features_data = []
    if not isinstance(features_data, list):
        raise InputError(
            "expected a list of features", file=file, line=line_of(data, "features"), key="features"
        )
    features = tuple(
        _feature(
            item, file, features_data.line_of(i) if hasattr(features_data, "line_of") else None, i
        )
        for i, item in enumerate(features_data)
    )
    at = line_of(data, "friction")
    friction = _param(data.get("friction", 1.0), PARAM_RANGES["friction"], file, at, "friction")
    return Scenario(
        name=str(data.get("name", Path(str(file)).stem)),
        description=str(data.get("description", "")),
        figure=str(data.get("figure", "")),
        friction=friction,
        features=features,
        source=str(file),
    )


def _feature(item: Any, file: Path | str, line: int | None, index: int) -> Feature:
    where = f"features[{index}]"
    if not isinstance(item, dict) or "type" not in item:
        raise InputError("expected a mapping with a 'type'", file=file, line=line, key=where)
    kind = item["type"]
    if kind not in FEATURE_PARAMS:
        what, kinds = f"unknown feature type {kind!r}", tuple(FEATURE_PARAMS)
        raise _unknown(what, kind, kinds, file, line_of(item, "type"), f"{where}.type")
    allowed = tuple(FEATURE_PARAMS[kind]) + OPTIONAL_PARAMS.get(kind, ())
    params: dict[str, Param] = {}
    for key, value in item.items():
        if key == "type":
            continue
        at, dotted = line_of(item, key), f"{where}.{key}"
        if key not in allowed:
            raise _unknown(f"unknown parameter of {kind}", key, allowed, file, at, dotted)
        params[key] = _param(value, param_range(str(kind), key), file, at, dotted)
    if kind == "rough":
        size = {k: params.get(k, FEATURE_PARAMS["rough"][k]) for k in ("length", "width", "cell")}
        if all(isinstance(v, (int, float)) for v in size.values()):
            cells = (size["length"] / size["cell"]) * (size["width"] / size["cell"])
            if cells > MAX_ROUGH_CELLS:
                raise InputError(
                    f"length / cell x width / cell = {cells:.0f} cells, more than "
                    f"{MAX_ROUGH_CELLS}; use a larger cell",
                    file=file,
                    line=line,
                    key=f"{where}.cell",
                )
    return Feature(kind=str(kind), params=params)


def _unknown(
    what: str, name: Any, allowed: tuple[str, ...], file, line: int | None, key: str
) -> InputError:
    """'<what> (did you mean X?); expected one of ...' for a name not in ``allowed``."""
    return InputError(
        f"{what}{suggest(str(name), allowed)}; expected one of {', '.join(allowed)}",
        file=file,
        line=line,
        key=key,
    )


def _check_range(value: Param, bounds: tuple[float, float], file, line, key: str) -> None:
    """A number, or every value a uniform or choice distribution can give (a normal's
    mean), within ``bounds``."""
    low, high = bounds
    if isinstance(value, (int, float)):
        values = [value]
    elif isinstance(value, Uniform):
        values = [value.low, value.high]
    elif isinstance(value, Choice):
        values = list(value.choices)
    else:
        values = [value.mean]
    for v in values:
        if not low <= v <= high:
            raise InputError(
                f"expected a value between {low:g} and {high:g}, got {v:g}",
                file=file,
                line=line,
                key=key,
            )


def _number(value: Any, file: Path | str, line: int | None, key: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"expected a number, got {value!r}", file=file, line=line, key=key)
    return float(value)


def _param(
    value: Any, bounds: tuple[float, float], file: Path | str, line: int | None, key: str
) -> Param:
    """A number or a distribution mapping, checked against ``bounds`` (:func:`_check_range`)."""
    param = _distribution(value, file, line, key)
    _check_range(param, bounds, file, line, key)
    return param


def _distribution(value: Any, file: Path | str, line: int | None, key: str) -> Param:
    """A number or a distribution mapping."""
    if not isinstance(value, dict):
        return _number(value, file, line, key)
    keys = set(value)
    if keys == {"mean", "sd"}:
        sd = _number(value["sd"], file, line, f"{key}.sd")
        if sd < 0:
            raise InputError("sd must be >= 0", file=file, line=line, key=f"{key}.sd")
        return Normal(_number(value["mean"], file, line, f"{key}.mean"), sd)
    if keys == {"uniform"}:
        bounds = value["uniform"]
        if not isinstance(bounds, list) or len(bounds) != 2:
            raise InputError("uniform needs [low, high]", file=file, line=line, key=key)
        low, high = (_number(b, file, line, key) for b in bounds)
        if not low <= high:
            raise InputError("uniform needs low <= high", file=file, line=line, key=key)
        return Uniform(low, high)
    if keys in ({"choices"}, {"choices", "p"}):
        choices = value["choices"]
        if not isinstance(choices, list) or not choices:
            raise InputError("choices must be a non-empty list", file=file, line=line, key=key)
        values = tuple(_number(c, file, line, f"{key}.choices") for c in choices)
        p = value.get("p", [1.0 / len(values)] * len(values))
        if not isinstance(p, list) or len(p) != len(values):
            raise InputError(
                "p must list one probability per choice", file=file, line=line, key=f"{key}.p"
            )
        probs = tuple(_number(q, file, line, f"{key}.p") for q in p)
        if min(probs) < 0 or abs(sum(probs) - 1.0) > 1e-6:
            raise InputError(
                f"p must be >= 0 and sum to 1, got {list(probs)}",
                file=file,
                line=line,
                key=f"{key}.p",
            )
        return Choice(values, probs)
    raise InputError(
        f"expected a number, {{mean, sd}}, {{uniform: [low, high]}} or {{choices, p}}, "
        f"got keys {sorted(keys)}",
        file=file,
        line=line,
        key=key,
    )
