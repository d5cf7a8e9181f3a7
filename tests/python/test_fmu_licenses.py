"""Every FMU carries, in documentation/licenses/, the license texts of exactly what its binary
holds, by the license table (cmake/license_table.cmake) and by the linker's own account.

The build writes, for each FMU, a manifest (build/licenses/<FMU>.json: the FMU, its binary, the
binary's link map, its components and the whole table), and the linker a link map of the binary
(-Wl,-Map). For each FMU:
1. Every input the link map shows in the binary (each archive a member was taken from, each object
   file loaded) belongs to a component of the table: an archive no entry claims fails, so a new
   library cannot come in without its license. The binary's own objects (its CMake object
   directory) are this project's.
2. The components so found are the FMU's linked components, no more, no fewer (header-only code
   and the body data the map cannot show: the table lists them).
3. The packed FMU's documentation/licenses/ holds each of its components' files, non-empty, and
   nothing else but the index README.txt: no license of a component it does not hold.
4. Its documentation/index.html points to the licenses folder.
The checks are functions of the map's text, the table and the zip's names, so that their failures
are tested too (a missing file, an archive of no component, a component not linked).

Run alone: VH_BUILD_DIR=build .venv/bin/python -m pytest -q tests/python/test_fmu_licenses.py
"""
from __future__ import annotations

import json
import re
import zipfile
from pathlib import Path, PurePosixPath

import pytest

FMUS = ["VirtualHuman.fmu", "VirtualHuman-fmi3.fmu", "Box.fmu", "Box-fmi3.fmu"]
LICENSES = "documentation/licenses/"
INDEX = "README.txt"

# GNU ld's map: "Archive member included ..." lists "archive(member)" at the start of a line; the
# memory map lists every input file as "LOAD path".
ARCHIVE_MEMBER = re.compile(r"^(\S+\.a)\((\S+)\)", re.MULTILINE)
LOADED = re.compile(r"^LOAD (\S+)$", re.MULTILINE)


def linked_inputs(link_map: str) -> tuple[set[str], set[str]]:
    """The archives that gave the binary at least one member, and the object files loaded whole
    (shared libraries are not in the binary: they are left out)."""
    archives = {match.group(1) for match in ARCHIVE_MEMBER.finditer(link_map)}
    objects = {path for path in LOADED.findall(link_map) if path.endswith(".o")}
    return archives, objects


def components_of_inputs(archives: set[str], objects: set[str], table: dict, project: str):
    """The components the inputs belong to, and the inputs no component of the table claims."""
    by_archive = {name: c for c, entry in table.items() for name in entry["archives"]}
    by_object = {name: c for c, entry in table.items() for name in entry["objects"]}
    found, unclaimed = set(), []
    for path in sorted(archives):
        name = PurePosixPath(path).name
        if name in by_archive:
            found.add(by_archive[name])
        else:
            unclaimed.append(path)
    for path in sorted(objects):
        name = PurePosixPath(path).name
        if "CMakeFiles/" in path and not PurePosixPath(path).is_absolute():
            found.add(project)  # the binary's own objects, compiled in this build tree
        elif name in by_object:
            found.add(by_object[name])
        else:
            unclaimed.append(path)
    return found, unclaimed


def license_folder_problems(names: list[str], components: list[str], table: dict) -> list[str]:
    """What is wrong with the licenses folder of a zip whose entries are <names> (with the size
    of each as ':size'), for an FMU of <components>."""
    sizes = {}
    for entry in names:
        name, _, size = entry.rpartition(":")
        if name.startswith(LICENSES) and not name.endswith("/"):
            sizes[name[len(LICENSES):]] = int(size)
    wanted = {INDEX} | {file for c in components for file in table[c]["files"]}
    problems = [f"{LICENSES}{file} is missing" for file in sorted(wanted - sizes.keys())]
    problems += [f"{LICENSES}{file} belongs to no component of this FMU"
                 for file in sorted(sizes.keys() - wanted)]
    problems += [f"{LICENSES}{file} is empty" for file in sorted(wanted & sizes.keys())
                 if sizes[file] == 0]
    return problems


def component_problems(found: set[str], components: list[str], table: dict) -> list[str]:
    """Linked components the FMU does not list, and listed linked ones the map does not show."""
    listed = {c for c in components if table[c]["kind"] == "linked"}
    return ([f"{c} is linked in but not among the FMU's components" for c in sorted(found - listed)]
            + [f"{c} is listed as linked but nothing of it is in the link map"
               for c in sorted(listed - found)])


def zip_entries(fmu: Path) -> list[str]:
    with zipfile.ZipFile(fmu) as archive:
        return [f"{info.filename}:{info.file_size}" for info in archive.infolist()]


@pytest.fixture(scope="module", params=FMUS)
def manifest(request, build_dir):
    path = build_dir / "licenses" / f"{request.param}.json"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: configure {build_dir} (cmake/licenses.cmake writes it)")
    data = json.loads(path.read_text())
    for key in ("fmu", "link_map"):
        if not Path(data[key]).is_file():
            pytest.fail(f"{data[key]} does not exist: cmake --build {build_dir}")
    return data


def test_every_linked_input_belongs_to_a_component(manifest):
    archives, objects = linked_inputs(Path(manifest["link_map"]).read_text())
    assert archives and objects, f"{manifest['link_map']} lists no archive member or object"
    _, unclaimed = components_of_inputs(archives, objects, manifest["table"],
                                        manifest["components"][0])
    assert not unclaimed, (f"{Path(manifest['fmu']).name}: in the binary but in no entry of "
                           f"cmake/license_table.cmake: {unclaimed}")


def test_the_fmu_lists_exactly_the_components_linked(manifest):
    archives, objects = linked_inputs(Path(manifest["link_map"]).read_text())
    found, _ = components_of_inputs(archives, objects, manifest["table"], manifest["components"][0])
    problems = component_problems(found, manifest["components"], manifest["table"])
    assert not problems, f"{Path(manifest['fmu']).name}: {problems}"


def test_the_fmu_carries_every_license_text_and_no_other(manifest):
    problems = license_folder_problems(zip_entries(Path(manifest["fmu"])), manifest["components"],
                                       manifest["table"])
    assert not problems, f"{Path(manifest['fmu']).name}: {problems}"


def test_the_documentation_points_to_the_licenses(manifest):
    with zipfile.ZipFile(manifest["fmu"]) as archive:
        page = archive.read("documentation/index.html").decode()
    assert 'href="licenses/README.txt"' in page


def test_the_body_carries_its_data_sources_and_the_box_does_not(manifest):
    body = Path(manifest["fmu"]).name.startswith("VirtualHuman")
    assert ("body-data" in manifest["components"]) == body
    assert ("NLopt" in manifest["components"]) == body


# The checks themselves, on made-up inputs: each kind of fault is found.
TABLE = {
    "VirtualHuman": {"kind": "linked", "archives": ["libvh_model.a"], "objects": [],
                     "files": ["VirtualHuman/LICENSE"]},
    "runtime": {"kind": "linked", "archives": ["libstdc++.a"], "objects": ["crti.o"],
                "files": ["runtime/GPL-3", "runtime/EXCEPTION"]},
    "headers": {"kind": "header-only", "archives": [], "objects": [], "files": ["headers/COPYING"]},
    "unused": {"kind": "linked", "archives": ["libunused.a"], "objects": [],
               "files": ["unused/LICENSE"]},
}
MAP = """Archive member included to satisfy reference by file (symbol)

/usr/lib/gcc/x86_64-linux-gnu/12/libstdc++.a(new_op.o)
                              CMakeFiles/Unit.dir/glue.cpp.o (_Znwm)
../model/libvh_model.a(plant.cpp.o)
                              CMakeFiles/Unit.dir/glue.cpp.o (plant)

Linker script and memory map

LOAD /usr/lib/x86_64-linux-gnu/crti.o
LOAD CMakeFiles/Unit.dir/glue.cpp.o
LOAD ../model/libvh_model.a
LOAD ../model/libunused.a
LOAD /lib/x86_64-linux-gnu/libc.so.6
"""
COMPONENTS = ["VirtualHuman", "runtime", "headers"]
GOOD_ZIP = [f"{LICENSES}{file}:10" for c in COMPONENTS for file in TABLE[c]["files"]] + [
    f"{LICENSES}{INDEX}:10", "documentation/index.html:10"]


def test_the_check_passes_a_complete_fmu():
    found, unclaimed = components_of_inputs(*linked_inputs(MAP), TABLE, "VirtualHuman")
    assert (found, unclaimed) == ({"VirtualHuman", "runtime"}, [])
    assert not component_problems(found, COMPONENTS, TABLE)
    assert not license_folder_problems(GOOD_ZIP, COMPONENTS, TABLE)


def test_the_check_finds_an_archive_of_no_component():
    new_map = MAP.replace("../model/libvh_model.a(plant.cpp.o)",
                          "../model/libvh_model.a(plant.cpp.o)\n/usr/lib/libnew.a(new.o)\n"
                          "                              x.o (new)")
    _, unclaimed = components_of_inputs(*linked_inputs(new_map), TABLE, "VirtualHuman")
    assert unclaimed == ["/usr/lib/libnew.a"]


def test_the_check_finds_a_missing_an_empty_and_a_foreign_license_file():
    missing = [entry for entry in GOOD_ZIP if "runtime/EXCEPTION" not in entry]
    assert license_folder_problems(missing, COMPONENTS, TABLE) == [
        f"{LICENSES}runtime/EXCEPTION is missing"]
    empty = [entry.replace("GPL-3:10", "GPL-3:0") for entry in GOOD_ZIP]
    assert license_folder_problems(empty, COMPONENTS, TABLE) == [f"{LICENSES}runtime/GPL-3 is empty"]
    foreign = GOOD_ZIP + [f"{LICENSES}unused/LICENSE:10"]
    assert license_folder_problems(foreign, COMPONENTS, TABLE) == [
        f"{LICENSES}unused/LICENSE belongs to no component of this FMU"]


def test_the_check_finds_a_component_listed_but_not_linked_and_one_linked_but_not_listed():
    assert component_problems({"VirtualHuman", "runtime"}, COMPONENTS + ["unused"], TABLE) == [
        "unused is listed as linked but nothing of it is in the link map"]
    assert component_problems({"VirtualHuman", "runtime", "unused"}, COMPONENTS, TABLE) == [
        "unused is linked in but not among the FMU's components"]
