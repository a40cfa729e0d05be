"""The variables of the packaged FMUs, read from the modelDescription.xml inside them."""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass
from pathlib import Path

#: component name in the system -> FMU file name
COMPONENTS = {"plant": "aiauv_plant.fmu", "controller": "aiauv_controller.fmu"}


@dataclass(frozen=True)
class Variable:
    name: str
    type: str  # Real, Integer, Boolean, String, Enumeration
    causality: str
    start: float | int | bool | None
    min: float | None
    max: float | None
    description: str


def _convert(ty: str, text: str | None):
    if text is None:
        return None
    if ty == "Real":
        return float(text)
    if ty in ("Integer", "Enumeration"):
        return int(text)
    if ty == "Boolean":
        return text in ("true", "1")
    return text


def read_variables(fmu: Path) -> dict[str, Variable]:
    """Every ScalarVariable of the FMU archive `fmu`, by name."""
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    out: dict[str, Variable] = {}
    for sv in root.iter("ScalarVariable"):
        elem = next(iter(sv))
        ty = elem.tag
        out[sv.get("name")] = Variable(
            name=sv.get("name"),
            type=ty,
            causality=sv.get("causality", "local"),
            start=_convert(ty, elem.get("start")),
            min=float(elem.get("min")) if elem.get("min") is not None else None,
            max=float(elem.get("max")) if elem.get("max") is not None else None,
            description=sv.get("description", ""),
        )
    return out


def read_components(fmu_dir: Path) -> dict[str, dict[str, Variable]]:
    """component -> variables, for both FMUs in `fmu_dir`."""
    return {c: read_variables(fmu_dir / f) for c, f in COMPONENTS.items()}
