"""``parastiff import``: a normalised parastiff URDF (tree + extension, SI, assembled at q = 0) from any supported description (URDF, xacro, SDF, MJCF)."""

from __future__ import annotations

import argparse
import sys

from .common import add_package_dir_argument, add_xacro_argument, xacro_arguments


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("import", help="write a normalised parastiff URDF from a robot description and its sidecar")
    p.add_argument("file", help="a URDF, xacro, SDF or MJCF file")
    p.add_argument("--sidecar", default=None, help="TOML file with closures, limbs and platform (default: <stem>.parastiff.toml beside it)")
    add_package_dir_argument(p)
    add_xacro_argument(p)
    p.add_argument("-o", "--output", required=True, help="the URDF to write (written whole or not at all)")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    from pathlib import Path

    from ...files import write_text
    from ...importing import default_sidecar, load_mechanism_from_string, normalized_description
    from ...importing.load import description_text, foreign_reader, normalized_foreign

    path = Path(args.file)
    sidecar = args.sidecar
    if sidecar is None and default_sidecar(path).exists():
        sidecar = default_sidecar(path)
    module = foreign_reader(path)
    xacro_args = xacro_arguments(args)
    if module is not None and not xacro_args:
        normalized = normalized_foreign(path, module, sidecar, args.package_dir)
    else:  # a URDF or xacro file (xacro arguments for another file are refused there)
        text = description_text(path, args.package_dir, xacro_args)
        normalized = normalized_description(text, str(path), sidecar, looked_for=default_sidecar(path))
    load_mechanism_from_string(normalized.text, source=args.output, name=path.stem)  # refuse what would not load
    written = write_text(args.output, normalized.text)
    for note in normalized.notes:
        sys.stderr.write(f"parastiff: note: {note}\n")
    print(f"wrote {written}")
    return 0
