"""The variables of the packaged FMUs, read from the modelDescription.xml inside them."""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, replace
from pathlib import Path

#: component name in the system -> FMU file name
COMPONENTS = {"plant": "aiauv_plant.fmu", "controller": "aiauv_controller.fmu"}
#: the system files beside the FMUs whose connections mark inputs as driven
SYSTEM_FILES = ("aiauv_tracking.ssp", "aiauv_tracking_sensed.ssp")


@dataclass(frozen=True)
class Variable:
    name: str
    type: str  # Real, Integer, Boolean, String, Enumeration
    causality: str
    start: float | int | bool | None
    min: float | None
    max: float | None
    description: str
    variability: str = "continuous"
    #: "component.output" of the connection that drives this input in a system file, if any
    connected_from: str | None = None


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
            variability=sv.get("variability", "continuous"),
        )
    return out


def read_connections(ssp: Path) -> dict[tuple[str, str], str]:
    """(component, input) -> "component.output" driving it, from the .ssd in `ssp`."""
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    out = {}
    for c in root.iter():
        if c.tag.endswith("}Connection") or c.tag == "Connection":
            out[(c.get("endElement"), c.get("endConnector"))] = f"{c.get('startElement')}.{c.get('startConnector')}"
    return out


def read_components(fmu_dir: Path) -> dict[str, dict[str, Variable]]:
    """component -> variables, for both FMUs in `fmu_dir`; an input that a system file
    there connects carries the output driving it (`connected_from`)."""
    comps = {c: read_variables(fmu_dir / f) for c, f in COMPONENTS.items()}
    for ssp in SYSTEM_FILES:
        if (fmu_dir / ssp).is_file():
            for (comp, name), src in read_connections(fmu_dir / ssp).items():
                v = comps.get(comp, {}).get(name)
                if v is not None and v.connected_from is None:
                    comps[comp][name] = replace(v, connected_from=src)
    return comps
