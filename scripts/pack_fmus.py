"""Packs the FMUs of every platform into one folder (scripts/package.sh runs it): each FMU's
model description, resources and documentation from the native tree's unpacked FMU, its
binaries from the tree of each platform (cmake/toolchains/zig-*.cmake).

    python3 scripts/pack_fmus.py NATIVE_TREE OUT_DIR PLATFORM=TREE [PLATFORM=TREE ...]

PLATFORM is an FMI 3.0 platform name: x86_64-linux, aarch64-linux, x86_64-windows. FMI 2.0 names
two of them (linux64, win64); it has no name for aarch64 Linux, and fmpy and fmusim look in
linux64 on an aarch64 host, so the aarch64 binary of an FMI 2.0 FMU ships in an FMU of its own,
<name>-aarch64.fmu, in its linux64 folder."""
from __future__ import annotations

import sys
import zipfile
from pathlib import Path

FMI2_PLATFORM = {"x86_64-linux": "linux64", "x86_64-windows": "win64"}
SUFFIX = {"x86_64-linux": ".so", "aarch64-linux": ".so", "x86_64-windows": ".dll"}
# name -> (unpacked FMU in the native tree, binary folder in a tree, binary name, FMI version,
# the binary's staged license folder in a tree: cmake/licenses.cmake, vh_binary_licenses)
UNITS = {
    "VirtualHuman.fmu": ("fmu/VirtualHuman", "fmu", "VirtualHuman", 2,
                         "fmu/VirtualHuman-licenses"),
    "VirtualHuman-fmi3.fmu": ("fmu/fmi3/VirtualHuman", "fmu/fmi3", "VirtualHuman", 3,
                              "fmu/fmi3/VirtualHuman_fmi3-licenses"),
    "Box.fmu": ("fmu/box/Box_fmu", "fmu/box", "Box", 2, "fmu/box/Box-licenses"),
    "Box-fmi3.fmu": ("fmu/box/Box_fmi3_fmu", "fmu/box/fmi3", "Box", 3,
                     "fmu/box/Box_fmi3-licenses"),
}
LICENSES = "documentation/licenses/"


def fmu_entries(unpacked: Path):
    """(archive name, file) of everything but the binaries and their licenses, in name order."""
    for path in sorted(unpacked.rglob("*")):
        name = path.relative_to(unpacked).as_posix()
        if path.is_file() and not name.startswith(("binaries/", LICENSES)):
            yield name, path


def license_entries(staged: dict) -> tuple:
    """The licenses of every binary: (archive name -> file) of the union of the staged folders
    (platform -> folder; a component's texts are the same wherever it is linked), and the index,
    README.txt, of each platform's folder one after the other."""
    files, index = {}, []
    for platform, folder in sorted(staged.items()):
        if not (folder / "README.txt").is_file():
            raise SystemExit(f"{folder} has no README.txt: build its tree first")
        for path in sorted(folder.rglob("*")):
            name = path.relative_to(folder).as_posix()
            if path.is_file() and name != "README.txt":
                files.setdefault(LICENSES + name, path)
        index.append(f"== The binaries for {platform} ==\n\n" + (folder / "README.txt").read_text())
    return files, "\n".join(index)


def write_fmu(out: Path, unpacked: Path, binaries: dict, staged: dict) -> None:
    """binaries: archive name -> file; staged: platform -> the binary's license folder. Written
    under a temporary name, renamed when complete."""
    if not (unpacked / "modelDescription.xml").is_file():
        raise SystemExit(f"{unpacked}: no modelDescription.xml (build the native tree first)")
    licenses, index = license_entries(staged)
    part = out.with_suffix(".part")
    with zipfile.ZipFile(part, "w", zipfile.ZIP_DEFLATED) as archive:
        for name, path in list(fmu_entries(unpacked)) + sorted({**binaries, **licenses}.items()):
            archive.write(path, name)
        archive.writestr(LICENSES + "README.txt", index)
    part.replace(out)
    print(f"pack_fmus: {out} ({', '.join(sorted(binaries))})")


def binary(tree: Path, folder: str, name: str, platform: str) -> Path:
    path = tree / folder / (name + SUFFIX[platform])
    if not path.is_file():
        raise SystemExit(f"{path} is missing: build {tree} first (scripts/package.sh)")
    return path


def main(argv: list) -> None:
    if len(argv) < 4:
        raise SystemExit(__doc__)
    native, out = Path(argv[1]), Path(argv[2])
    trees = dict(arg.split("=", 1) for arg in argv[3:])
    unknown = set(trees) - set(SUFFIX)
    if unknown:
        raise SystemExit(f"unknown platforms {sorted(unknown)}: {sorted(SUFFIX)}")
    out.mkdir(parents=True, exist_ok=True)
    for fmu_name, (unpacked, folder, name, version, licenses) in UNITS.items():
        files, staged = {}, {}
        for platform, tree in trees.items():
            directory = platform if version == 3 else FMI2_PLATFORM.get(platform)
            if directory:
                suffix = SUFFIX[platform]
                files[f"binaries/{directory}/{name}{suffix}"] = binary(Path(tree), folder, name,
                                                                       platform)
                staged[platform] = Path(tree) / licenses
        write_fmu(out / fmu_name, native / unpacked, files, staged)
        if version == 2 and "aarch64-linux" in trees:
            tree = Path(trees["aarch64-linux"])
            aarch64 = {f"binaries/linux64/{name}.so": binary(tree, folder, name, "aarch64-linux")}
            write_fmu(out / fmu_name.replace(".fmu", "-aarch64.fmu"), native / unpacked, aarch64,
                      {"aarch64-linux": tree / licenses})


if __name__ == "__main__":
    main(sys.argv)
