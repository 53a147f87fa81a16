#!/usr/bin/env python3
"""Writes, or checks, the ROS 2 interface files of the package octotrav_msgs from the IDL.

The IDL in idl/ is the one definition of the wire. ROS 2 sees the same types as .msg and .srv
files; this script derives them (names without the trailing underscore, ROS 2 field types, the
services without the 16-byte request header that rmw adds itself) so that the two cannot drift:

    idl_to_ros2.py --write   (re)writes idl/octotrav_msgs/msg/*.msg and srv/*.srv
    idl_to_ros2.py --check   exit 1 and name the difference when the files differ
"""

import argparse
import pathlib
import re
import sys

IDL_DIR = pathlib.Path(__file__).resolve().parents[1]
PKG_DIR = IDL_DIR / "octotrav_msgs"
HEADER_FIELDS = {"client_guid_", "sequence_number_"}

PRIMITIVES = {
    "boolean": "bool",
    "int8": "int8",
    "uint8": "uint8",
    "int16": "int16",
    "uint16": "uint16",
    "int32": "int32",
    "uint32": "uint32",
    "int64": "int64",
    "uint64": "uint64",
    "float": "float32",
    "double": "float64",
    "string": "string",
}

STRUCT_RE = re.compile(r"@final\s+struct\s+(\w+)_\s*\{(.*?)\};", re.S)
FIELD_RE = re.compile(r"^\s*(sequence<\s*([\w:]+)\s*>|[\w:]+)\s+(\w+)_(?:\[(\d+)\])?;\s*(?://\s*(.*))?$")


def ros_type(idl_type: str, own_pkg: str = "octotrav_msgs") -> str:
    if idl_type in PRIMITIVES:
        return PRIMITIVES[idl_type]
    parts = idl_type.split("::")  # pkg::msg::dds_::Name_, or Name_ of the same module
    if len(parts) == 1:
        return idl_type.rstrip("_")
    pkg, name = parts[0], parts[-1].rstrip("_")
    return name if pkg == own_pkg else f"{pkg}/{name}"


def fields(body: str):
    out = []
    for line in body.splitlines():
        m = FIELD_RE.match(line)
        if not m:
            continue
        whole, seq_of, name, array, comment = m.groups()
        if name + "_" in HEADER_FIELDS:
            continue
        if seq_of:
            t = ros_type(seq_of) + "[]"
        else:
            t = ros_type(whole) + (f"[{array}]" if array else "")
        out.append((t, name, (comment or "").strip()))
    return out


def render(fs) -> str:
    return "".join(f"{t} {n}" + (f"  # {c}" if c else "") + "\n" for t, n, c in fs)


def generate():
    files = {}
    msgs = (IDL_DIR / "OctoTravMsgs.idl").read_text()
    for name, body in STRUCT_RE.findall(msgs):
        files[f"msg/{name}.msg"] = render(fields(body))
    srvs = dict(STRUCT_RE.findall((IDL_DIR / "OctoTravSrvs.idl").read_text()))
    for name in sorted(n[: -len("_Request")] for n in srvs if n.endswith("_Request")):
        req = fields(srvs[name + "_Request"])
        # ROS 2 writes an empty request as this one member: the .srv leaves it out.
        req = [f for f in req if f[1] != "structure_needs_at_least_one_member"]
        rsp = fields(srvs[name + "_Response"])
        files[f"srv/{name}.srv"] = render(req) + "---\n" + render(rsp)
    return files


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true")
    mode.add_argument("--check", action="store_true")
    args = ap.parse_args()
    files = generate()
    if args.write:
        for rel, text in files.items():
            path = PKG_DIR / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
        return 0
    bad = []
    for rel, text in files.items():
        path = PKG_DIR / rel
        if not path.exists():
            bad.append(f"{rel}: missing (run idl_to_ros2.py --write)")
        elif path.read_text() != text:
            bad.append(f"{rel}: differs from the IDL (run idl_to_ros2.py --write)")
    for kind in ("msg", "srv"):
        for path in sorted((PKG_DIR / kind).glob(f"*.{kind}")):
            if f"{kind}/{path.name}" not in files:
                bad.append(f"{kind}/{path.name}: has no IDL type")
    for line in bad:
        print(line, file=sys.stderr)
    print(f"{len(files) - len(bad)} passed, {len(bad)} failed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
