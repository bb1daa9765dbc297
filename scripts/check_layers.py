#!/usr/bin/env python3
"""Fails when a module includes a header of a module above it.

The order, bottom up, is the `layers:` line of docs/ARCHITECTURE.md (the one
place it is stated). A module is a top folder (vk/, cca/, shaders/) or a folder
of src/; an include names a module by its first path component
("track/tracker.h" is module track). Includes that name no module (system
headers, generated shader headers, include/cca_tracker/) are not checked.

Usage: check_layers.py [--root DIR] [--doc FILE]
Prints one line per backward include and exits 1 if there is any; 2 when the
order cannot be read or a source folder is in no layer.
"""
import argparse
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".comp", ".glsl"}
TOP_MODULES = ("vk", "cca", "shaders")


def read_layers(doc: pathlib.Path) -> list[str]:
    for line in doc.read_text(encoding="utf-8").splitlines():
        if line.startswith("layers:"):
            layers = line[len("layers:"):].split()
            if len(set(layers)) != len(layers):
                raise ValueError(f"{doc}: a module is listed twice in the layers line")
            return layers
    raise ValueError(f"{doc}: no line starting with 'layers:'")


def module_folders(root: pathlib.Path) -> dict[str, pathlib.Path]:
    folders = {name: root / name for name in TOP_MODULES if (root / name).is_dir()}
    src = root / "src"
    if src.is_dir():
        folders.update({p.name: p for p in sorted(src.iterdir()) if p.is_dir()})
    return folders


def backward_includes(root: pathlib.Path, layers: list[str]) -> list[str]:
    rank = {name: i for i, name in enumerate(layers)}
    problems = []
    for module, folder in module_folders(root).items():
        if module not in rank:
            raise ValueError(f"{folder.relative_to(root)} is in no layer of the 'layers:' line")
        for path in sorted(folder.rglob("*")):
            if path.suffix not in SOURCE_SUFFIXES or not path.is_file():
                continue
            for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
                match = INCLUDE.match(line)
                if not match or "/" not in match.group(1):
                    continue
                target = match.group(1).split("/", 1)[0]
                if target in rank and rank[target] > rank[module]:
                    problems.append(f"{path.relative_to(root)}:{number}: module {module} includes "
                                    f"\"{match.group(1)}\" of module {target}, which is above it")
    return problems


def main() -> int:
    here = pathlib.Path(__file__).resolve().parent.parent
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=pathlib.Path, default=here, help="source tree (default: this one)")
    parser.add_argument("--doc", type=pathlib.Path, help="the file with the layers line (default: ROOT/docs/ARCHITECTURE.md)")
    args = parser.parse_args()
    doc = args.doc or args.root / "docs" / "ARCHITECTURE.md"
    try:
        problems = backward_includes(args.root, read_layers(doc))
    except (OSError, ValueError) as e:
        print(f"check_layers: {e}", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    if problems:
        print(f"check_layers: {len(problems)} include(s) against the order in {doc}", file=sys.stderr)
        return 1
    print(f"check_layers: every include runs down the layers of {doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
