"""Writing an SSP 1.0 system (SystemStructure.ssd, and the .ssp zip with its FMUs) from the FMUs'
model descriptions.

Why it is generated and not checked in: the connectors, their units and the connections all
follow from the two modelDescription.xml files (connections are made by matching names), so a
rebuilt FMU with new ports gives a new SSD without anyone editing XML.

What the readers need (each was read in its source, and each reads this file):
- libcosim (boost property_tree) and Ecos (pugixml) match element names literally, prefix
  included: the prefixes must be exactly `ssd:`, `ssc:` and `ssv:`;
- libcosim iterates over every child of `ssd:Elements` and `ssd:Connections` as a component or
  a connection, so nothing else may stand there; every connector needs a type child
  (`ssc:Real`, ...), or libcosim refuses it;
- parameter sets are inline (`ssd:ParameterValues/ssv:ParameterSet`), one per component, all of
  one name: Ecos applies a set by that name (`init(parameter_set=NAME)`), libcosim applies each
  component's first set by default;
- OMSimulator 3.0 opens an SSP only with its vendor annotation on the root system (DESIGN.md, "SSP
  files"); libcosim reads `com.opensimulationplatform`'s fixed-step algorithm from the default
  experiment when its caller gives no step. Vendor annotations are allowed by SSP 1.0 and the
  other readers skip them.
"""
from __future__ import annotations

import dataclasses
import os
import zipfile
from pathlib import Path
from typing import Iterable, Mapping, Sequence

from lxml import etree

NS = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    # OMSimulator's namespace, as its own exports write it
    "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
    # libcosim's (OSP) annotation namespace
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
SSD_NAME = "SystemStructure.ssd"
BASE_UNIT_KEYS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset")
_KINDS = {"input": "input", "output": "output", "parameter": "parameter",
          "calculatedParameter": "calculatedParameter"}
_FMI3_TYPES = {"Float64": "Real", "Float32": "Real", "Int32": "Integer", "Int64": "Integer",
               "UInt32": "Integer", "Int16": "Integer", "UInt16": "Integer", "Int8": "Integer",
               "UInt8": "Integer", "UInt64": "Integer"}


def _q(prefix: str, tag: str) -> str:
    return f"{{{NS[prefix]}}}{tag}"


def literal(value) -> str:
    """A value as SSP's XML writes it: Booleans as true/false, doubles as the shortest text
    that reads back to the same double."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)
    return str(value)


@dataclasses.dataclass(frozen=True)
class Connector:
    """One SSD connector: an FMU variable by name, its kind and type (FMI 2.0 type names)."""
    name: str
    kind: str
    type: str
    unit: str | None = None
    description: str | None = None


@dataclasses.dataclass
class ComponentSpec:
    """One FMU component of the system: its name, where the FMU goes inside the SSP, its
    connectors and its parameter set (variable name -> value; bool, int, float or str)."""
    name: str
    source: str
    connectors: list[Connector]
    parameters: dict = dataclasses.field(default_factory=dict)


def connector_type(variable) -> str:
    """The FMI 2.0 type name (Real, Integer, Boolean, String) of an FMI 2.0 or 3.0 variable."""
    return _FMI3_TYPES.get(variable.type, variable.type)


def connectors_from_model_description(md) -> list[Connector]:
    """Every input, output, parameter and calculated parameter of the FMU as a connector, in the
    model description's order. Units without an SI base-unit form (e.g. N/m1.5) are left off the
    connector (SSP requires a BaseUnit for each ssc:Unit) and named in its description."""
    units = {u.name: u for u in md.unitDefinitions}
    connectors = []
    for v in md.modelVariables:
        kind = _KINDS.get(v.causality)
        if kind is None or connector_type(v) not in ("Real", "Integer", "Boolean", "String"):
            continue
        if getattr(v, "dimensions", None):  # an FMI 3.0 array: SSP 1.0 has no array connector
            continue
        unit = getattr(v, "unit", None) or (v.declaredType.unit if v.declaredType else None)
        description = None
        if unit is not None and unit != "1" and (unit not in units or units[unit].baseUnit is None):
            description, unit = f"unit {unit} (no SI base-unit form)", None
        connectors.append(Connector(v.name, kind, connector_type(v), unit, description))
    return connectors


def connections_by_name(start: ComponentSpec, end: ComponentSpec) -> list[tuple]:
    """Every output of `start` that has an input of the same name and type in `end`, as
    (startElement, startConnector, endElement, endConnector)."""
    inputs = {c.name: c for c in end.connectors if c.kind == "input"}
    return [(start.name, c.name, end.name, c.name) for c in start.connectors
            if c.kind == "output" and c.name in inputs and inputs[c.name].type == c.type]


def units_used(components: Sequence[ComponentSpec], *mds) -> list:
    """(name, base-unit dict) of every unit a connector uses, from the FMUs' unit definitions."""
    definitions = {}
    for md in mds:
        for u in md.unitDefinitions:
            definitions.setdefault(u.name, u)
    used = sorted({c.unit for comp in components for c in comp.connectors if c.unit})
    result = []
    for name in used:
        base = definitions[name].baseUnit if name in definitions else None
        values = {}
        if base is not None:
            for key in BASE_UNIT_KEYS:
                value = getattr(base, key, None)
                default = 1.0 if key == "factor" else 0
                if value is not None and value != default:
                    values[key] = value
        result.append((name, values))
    return result


def _type_element(parent, prefix: str, type_name: str, unit: str | None = None, value=None):
    element = etree.SubElement(parent, _q(prefix, type_name))
    if value is not None:
        element.set("value", literal(value))
    if unit is not None and type_name == "Real":
        element.set("unit", unit)
    return element


def ssd_tree(system_name: str, components: Sequence[ComponentSpec],
             connections: Iterable[tuple], units: Sequence[tuple], *, parameter_set: str,
             start_time: float, stop_time: float, step_size: float) -> etree._ElementTree:
    """The SystemStructureDescription as an lxml tree (SSP 1.0)."""
    root = etree.Element(_q("ssd", "SystemStructureDescription"), nsmap=NS)
    root.set("version", "1.0")
    root.set("name", system_name)
    root.set("generationTool", "examples/vhfmu/ssd_write.py")

    system = etree.SubElement(root, _q("ssd", "System"), name=system_name)
    elements = etree.SubElement(system, _q("ssd", "Elements"))
    for comp in components:
        element = etree.SubElement(elements, _q("ssd", "Component"), name=comp.name,
                                   type="application/x-fmu-sharedlibrary", source=comp.source)
        connectors = etree.SubElement(element, _q("ssd", "Connectors"))
        for c in comp.connectors:
            node = etree.SubElement(connectors, _q("ssd", "Connector"), name=c.name, kind=c.kind)
            if c.description:
                node.set("description", c.description)
            _type_element(node, "ssc", c.type, c.unit)
        if comp.parameters:
            by_name = {c.name: c for c in comp.connectors}
            bindings = etree.SubElement(element, _q("ssd", "ParameterBindings"))
            binding = etree.SubElement(bindings, _q("ssd", "ParameterBinding"))
            values = etree.SubElement(binding, _q("ssd", "ParameterValues"))
            pset = etree.SubElement(values, _q("ssv", "ParameterSet"), version="1.0",
                                    name=parameter_set)
            parameters = etree.SubElement(pset, _q("ssv", "Parameters"))
            for name, value in comp.parameters.items():
                connector = by_name[name]
                parameter = etree.SubElement(parameters, _q("ssv", "Parameter"), name=name)
                _type_element(parameter, "ssv", connector.type, connector.unit,
                              _typed(value, connector.type))

    links = etree.SubElement(system, _q("ssd", "Connections"))
    for start_element, start_connector, end_element, end_connector in connections:
        etree.SubElement(links, _q("ssd", "Connection"), startElement=start_element,
                         startConnector=start_connector, endElement=end_element,
                         endConnector=end_connector)

    # OMSimulator's vendor annotation on the root system (DESIGN.md, "SSP files")
    annotations = etree.SubElement(system, _q("ssd", "Annotations"))
    annotation = etree.SubElement(annotations, _q("ssc", "Annotation"), type="org.openmodelica")
    oms = etree.SubElement(annotation, _q("oms", "Annotations"))
    info = etree.SubElement(oms, _q("oms", "SimulationInformation"))
    etree.SubElement(info, _q("oms", "FixedStepMaster"), description="oms-ma",
                     stepSize=literal(float(step_size)))

    if units:
        units_node = etree.SubElement(root, _q("ssd", "Units"))
        for name, base in units:
            unit = etree.SubElement(units_node, _q("ssc", "Unit"), name=name)
            base_node = etree.SubElement(unit, _q("ssc", "BaseUnit"))
            for key, value in base.items():
                base_node.set(key, literal(value))

    experiment = etree.SubElement(root, _q("ssd", "DefaultExperiment"),
                                  startTime=literal(float(start_time)),
                                  stopTime=literal(float(stop_time)))
    exp_annotations = etree.SubElement(experiment, _q("ssd", "Annotations"))
    osp = etree.SubElement(exp_annotations, _q("ssc", "Annotation"),
                           type="com.opensimulationplatform")
    algorithm = etree.SubElement(osp, _q("osp", "Algorithm"))
    etree.SubElement(algorithm, _q("osp", "FixedStepAlgorithm"),
                     baseStepSize=literal(float(step_size)))
    return etree.ElementTree(root)


def _typed(value, type_name: str):
    if type_name == "Real":
        return float(value)
    if type_name == "Integer":
        return int(value)
    if type_name == "Boolean":
        if isinstance(value, str):
            return value.strip().lower() in ("1", "true")
        return bool(value)
    return str(value)


def ssd_bytes(tree: etree._ElementTree) -> bytes:
    return etree.tostring(tree, xml_declaration=True, encoding="UTF-8", pretty_print=True)


def write_ssp(out: str | os.PathLike, ssd: bytes, fmus: Mapping[str, str | os.PathLike]):
    """The SSP: a zip with SystemStructure.ssd at its root and each FMU at its source path
    (e.g. resources/Box.fmu). An `out` without the .ssp suffix is written as a directory with
    the same layout, which the Python master and Ecos also read."""
    out = Path(out)
    if out.suffix == ".ssp":
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_name(out.name + ".part")
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as zf:
            zf.writestr(SSD_NAME, ssd)
            for source, fmu in fmus.items():
                zf.write(fmu, source, compress_type=zipfile.ZIP_STORED)  # FMUs are zips already
        os.replace(tmp, out)
    else:
        out.mkdir(parents=True, exist_ok=True)
        (out / SSD_NAME).write_bytes(ssd)
        for source, fmu in fmus.items():
            target = out / source
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(Path(fmu).read_bytes())
    return out
