"""Reading an SSP 1.0 system for the Python co-simulation master: components, connections,
parameter sets, default experiment and step.

Why a reader of our own and not fmpy.ssp.ssd.read_ssd: fmpy's reads only from a zip, and the
master also runs a system laid out as a directory (SystemStructure.ssd next to resources/), so
that an FMU can be swapped without repacking; and the master needs the parameter values typed
(fmpy keeps them as strings). fmpy's reader still validates the .ssp against the SSP 1.0 schemas
(tests/python/test_cosim.py). Only what a flat system of FMU components needs is read; nested
systems and signal dictionaries are refused with a message.
"""
from __future__ import annotations

import dataclasses
import tempfile
import zipfile
from pathlib import Path

from lxml import etree

from .ssd_write import NS, SSD_NAME


@dataclasses.dataclass
class Component:
    name: str
    source: str
    path: Path                                              # the FMU file on disk
    parameters: dict = dataclasses.field(default_factory=dict)  # name -> typed value


@dataclasses.dataclass
class SystemStructure:
    """A flat SSP system: its FMU components in document order, its connections as
    (startElement, startConnector, endElement, endConnector), the default experiment and the
    fixed step its vendor annotations give (None when they give none)."""
    name: str
    components: list[Component]
    connections: list[tuple]
    start_time: float = 0.0
    stop_time: float | None = None
    step_size: float | None = None
    directory: Path | None = None
    _tmp: object = dataclasses.field(default=None, repr=False)

    def component(self, name: str) -> Component:
        for c in self.components:
            if c.name == name:
                return c
        raise KeyError(f"no component {name!r} in system {self.name!r}")


def _value(node):
    """(type, typed value) of an ssv:Real / Integer / Boolean / String node."""
    tag = etree.QName(node).localname
    text = node.get("value")
    if tag == "Real":
        return float(text)
    if tag == "Integer":
        return int(text)
    if tag == "Boolean":
        return text.strip() in ("true", "1")
    if tag == "String":
        return text
    raise ValueError(f"parameter type {tag} is not supported")


def _parameter_sets(component_node, directory: Path, set_name: str | None) -> dict:
    """The component's parameters: every inline or referenced ssv:ParameterSet (or only the one
    named `set_name`), later ones overriding earlier ones."""
    values = {}
    for binding in component_node.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS):
        sets = binding.findall("ssd:ParameterValues/ssv:ParameterSet", NS)
        source = binding.get("source")
        if source:
            sets.append(etree.parse(str(directory / source)).getroot())
        for pset in sets:
            if set_name is not None and pset.get("name") != set_name:
                continue
            for p in pset.findall("ssv:Parameters/ssv:Parameter", NS):
                typed = [child for child in p if isinstance(child.tag, str)]
                values[p.get("name")] = _value(typed[0])
    return values


def _step_from_annotations(root) -> float | None:
    """The fixed step of OMSimulator's FixedStepMaster or of OSP's FixedStepAlgorithm."""
    node = root.find(".//oms:FixedStepMaster", NS)
    if node is not None and node.get("stepSize"):
        return float(node.get("stepSize"))
    node = root.find(".//osp:FixedStepAlgorithm", NS)
    if node is not None and node.get("baseStepSize"):
        return float(node.get("baseStepSize"))
    return None


def read_system(path, parameter_set: str | None = None) -> SystemStructure:
    """The system of an .ssp file, of a directory holding SystemStructure.ssd, or of an .ssd
    file (FMU sources relative to its directory). An .ssp is extracted to a temporary
    directory that lives as long as the returned object."""
    path = Path(path)
    tmp = None
    if path.is_dir():
        directory, ssd = path, path / SSD_NAME
    elif path.suffix == ".ssd":
        directory, ssd = path.parent, path
    else:
        tmp = tempfile.TemporaryDirectory(prefix="ssp_")
        with zipfile.ZipFile(path) as zf:
            zf.extractall(tmp.name)
        directory = Path(tmp.name)
        ssd = directory / SSD_NAME
    root = etree.parse(str(ssd)).getroot()
    system = root.find("ssd:System", NS)
    if system.find("ssd:Elements/ssd:System", NS) is not None:
        raise ValueError(f"{path}: nested systems are not supported by this master")
    components = []
    for node in system.findall("ssd:Elements/ssd:Component", NS):
        source = node.get("source")
        components.append(Component(node.get("name"), source, directory / source,
                                    _parameter_sets(node, directory, parameter_set)))
    connections = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
                    c.get("endConnector"))
                   for c in system.findall("ssd:Connections/ssd:Connection", NS)]
    for start_element, start_connector, end_element, end_connector in connections:
        if not start_element or not end_element:
            raise ValueError(f"{path}: connection {start_connector} -> {end_connector} leaves "
                             "the system; only component-to-component connections are supported")
    experiment = root.find("ssd:DefaultExperiment", NS)
    start = float(experiment.get("startTime", 0.0)) if experiment is not None else 0.0
    stop = experiment.get("stopTime") if experiment is not None else None
    return SystemStructure(system.get("name"), components, connections, start,
                           float(stop) if stop is not None else None,
                           _step_from_annotations(root), directory, tmp)


def subsystem(system: SystemStructure, names) -> SystemStructure:
    """The system with only the named components and the connections among them (e.g. the
    body alone, for the uncoupled run that a coupled one is compared with)."""
    keep = set(names)
    return dataclasses.replace(
        system, components=[c for c in system.components if c.name in keep],
        connections=[c for c in system.connections if c[0] in keep and c[2] in keep])
