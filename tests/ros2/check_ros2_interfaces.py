#!/usr/bin/env python3
"""Checks that the ROS 2 package idl/octotrav_msgs says what the IDL says.

Both sides are parsed here on their own (not generated from one another): every @final struct
of the modules octotrav_msgs::msg::dds_ and octotrav_msgs::srv::dds_ in idl/*.idl, and every
.msg and .srv file of the package. They must agree field for field: name, type and order; the
services' IDL structs must start with the 16-byte request header (uint64 client_guid_, int64
sequence_number_), which rmw adds and the .srv leaves out. A member line the IDL parser here
cannot read is an error, not skipped. The package's dependencies must name every package the
files use.

    check_ros2_interfaces.py [IDL_DIR]      exit 1 and name each difference
    check_ros2_interfaces.py --self-test    checks that altered copies are caught
"""

import pathlib
import re
import shutil
import sys
import tempfile

PRIMITIVES = {
    "boolean": "bool", "octet": "byte", "char": "char", "int8": "int8", "uint8": "uint8",
    "int16": "int16", "uint16": "uint16", "int32": "int32", "uint32": "uint32",
    "int64": "int64", "uint64": "uint64", "float": "float32", "double": "float64",
    "string": "string",
}
ROS_PRIMITIVES = set(PRIMITIVES.values())
HEADER = [("uint64", "client_guid"), ("int64", "sequence_number")]
EMPTY_MEMBER = ("uint8", "structure_needs_at_least_one_member")


class Problem(Exception):
    pass


def strip_idl_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def ros_type_of_idl(t, where, pkg):
    t = t.strip()
    m = re.fullmatch(r"sequence\s*<\s*([\w:]+)\s*>", t)
    if m:
        return ros_type_of_idl(m.group(1), where, pkg) + "[]"
    if t in PRIMITIVES:
        return PRIMITIVES[t]
    if re.fullmatch(r"[A-Z]\w*_", t):
        return f"{pkg}/{t[:-1]}"  # a type of the same module
    parts = t.split("::")
    if len(parts) != 4 or parts[1] not in ("msg", "srv") or parts[2] != "dds_" or not parts[3].endswith("_"):
        raise Problem(f"{where}: type '{t}' is not a primitive nor <pkg>::msg::dds_::<Name>_")
    return f"{parts[0]}/{parts[3][:-1]}"


def parse_idl(idl_dir):
    """{(kind, Name): [(ros type, name)]} for the octotrav_msgs structs of every .idl file."""
    types = {}
    for path in sorted(pathlib.Path(idl_dir).glob("*.idl")):
        text = strip_idl_comments(path.read_text())
        stack = []  # module names
        pos = 0
        token = re.compile(r"module\s+(\w+)\s*\{|@final\s+struct\s+(\w+)\s*\{|struct\s+(\w+)\s*\{|\}\s*;|#[^\n]*")
        while True:
            m = token.search(text, pos)
            if not m:
                break
            pos = m.end()
            if m.group(1):
                stack.append(m.group(1))
            elif m.group(2) or m.group(3):
                name = m.group(2) or m.group(3)
                end = text.index("};", pos)
                body = text[pos:end]
                pos = end + 2
                if stack[:1] != ["octotrav_msgs"]:
                    continue
                where = f"{path.name}: {'::'.join(stack)}::{name}"
                if not m.group(2):
                    raise Problem(f"{where}: not @final")
                if len(stack) != 3 or stack[2] != "dds_" or not name.endswith("_"):
                    raise Problem(f"{where}: not named <pkg>::msg|srv::dds_::<Name>_")
                fields = []
                for decl in body.split(";"):
                    decl = " ".join(decl.split())
                    if not decl:
                        continue
                    fm = re.fullmatch(r"(sequence\s*<\s*[\w:]+\s*>|[\w:]+)\s+(\w+)_(?:\[(\d+)\])?", decl)
                    if not fm:
                        raise Problem(f"{where}: cannot read member '{decl}'")
                    t = ros_type_of_idl(fm.group(1), where, stack[0])
                    if fm.group(3):
                        t += f"[{fm.group(3)}]"
                    fields.append((t, fm.group(2)))
                types[(stack[1], name[:-1])] = fields
            elif m.group(0).startswith("}"):
                if stack:
                    stack.pop()
    return types


def parse_ros_fields(lines, where):
    fields = []
    for n, line in enumerate(lines, 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        if "=" in line.split()[1] if len(line.split()) > 1 else False:
            raise Problem(f"{where}:{n}: constants are not in the IDL")
        parts = line.split()
        if len(parts) not in (2, 3) or not re.fullmatch(r"[a-z][a-z0-9_]*", parts[1]):
            raise Problem(f"{where}:{n}: cannot read '{line}'")
        t = parts[0]
        base = re.sub(r"\[\d*\]$", "", t)
        if base not in ROS_PRIMITIVES and not re.fullmatch(r"([a-z][a-z0-9_]*/)?[A-Z]\w*", base):
            raise Problem(f"{where}:{n}: type '{t}' is not a ROS 2 type")
        if base not in ROS_PRIMITIVES and "/" not in base:
            t = "octotrav_msgs/" + t  # a type of the package itself
        fields.append((t, parts[1]))
    return fields


def parse_package(pkg):
    types = {}
    for path in sorted((pkg / "msg").glob("*.msg")):
        types[("msg", path.stem)] = parse_ros_fields(path.read_text().splitlines(), path.name)
    for path in sorted((pkg / "srv").glob("*.srv")):
        lines = path.read_text().splitlines()
        seps = [i for i, l in enumerate(lines) if l.strip() == "---"]
        if len(seps) != 1:
            raise Problem(f"{path.name}: needs exactly one '---' line")
        types[("srv", path.stem + "_Request")] = parse_ros_fields(lines[: seps[0]], path.name)
        types[("srv", path.stem + "_Response")] = parse_ros_fields(lines[seps[0] + 1 :], path.name)
    return types


def compare(idl, ros, pkg):
    bad = []
    for key in sorted(set(idl) | set(ros)):
        kind, name = key
        label = f"{kind}/{name}"
        if key not in ros:
            bad.append(f"{label}: in the IDL, no .{kind} file")
            continue
        if key not in idl:
            bad.append(f"{label}: in the package, not in the IDL")
            continue
        want = idl[key]
        if kind == "srv":
            if want[:2] != HEADER:
                bad.append(f"{label}: the IDL struct does not start with the request header {HEADER}")
                continue
            want = want[2:]
            if want == [EMPTY_MEMBER]:
                want = []  # ROS 2's placeholder of an empty request
        have = ros[key]
        if have != want:
            for i in range(max(len(have), len(want))):
                h = have[i] if i < len(have) else None
                w = want[i] if i < len(want) else None
                if h != w:
                    bad.append(f"{label}: field {i + 1}: package has {h}, IDL has {w}")
                    break
    used = {t.split("/")[0].rstrip("[]") for fs in ros.values() for t, _ in fs if "/" in t}
    used.discard("octotrav_msgs")
    xml = (pkg / "package.xml").read_text()
    cmake = (pkg / "CMakeLists.txt").read_text()
    for dep in sorted(used):
        if f"<depend>{dep}</depend>" not in xml:
            bad.append(f"package.xml: no <depend>{dep}</depend>")
        if not re.search(rf"DEPENDENCIES[^)]*\b{dep}\b", cmake):
            bad.append(f"CMakeLists.txt: {dep} not in DEPENDENCIES")
    return bad


def check(idl_dir):
    idl_dir = pathlib.Path(idl_dir)
    pkg = idl_dir / "octotrav_msgs"
    try:
        idl = parse_idl(idl_dir)
        ros = parse_package(pkg)
    except Problem as e:
        return [str(e)]
    if not idl:
        return ["no octotrav_msgs types found in the IDL"]
    return compare(idl, ros, pkg)


def self_test(idl_dir):
    """Each alteration of a copy must be reported; the unaltered copy must pass."""
    alterations = {
        "swap two fields": ("octotrav_msgs/msg/Voxel.msg", lambda t: "\n".join(
            [t.splitlines()[1], t.splitlines()[0]] + t.splitlines()[2:]) + "\n"),
        "change a type": ("octotrav_msgs/msg/Voxel.msg", lambda t: t.replace("float32 t", "float64 t", 1)),
        "drop a field": ("octotrav_msgs/srv/QueryPoints.srv", lambda t: "\n".join(
            l for l in t.splitlines() if not l.startswith("uint64 revision")) + "\n"),
        "rename a field": ("octotrav_msgs/srv/QueryBox.srv", lambda t: t.replace("uint32 limit", "uint32 max", 1)),
        "unreadable IDL member": ("OctoTravMsgs.idl", lambda t: t.replace("float t_;", "float<3> t_;", 1)),
        "IDL field type": ("OctoTravMsgs.idl", lambda t: t.replace("float sigma2_;", "double sigma2_;", 1)),
        "missing dependency": ("octotrav_msgs/package.xml", lambda t: t.replace("<depend>geometry_msgs</depend>", "", 1)),
        "request header": ("OctoTravSrvs.idl", lambda t: t.replace("int64 sequence_number_;", "int32 sequence_number_;", 1)),
    }
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        base = pathlib.Path(tmp) / "idl"
        shutil.copytree(idl_dir, base, ignore=shutil.ignore_patterns("tools", "include"))
        if check(base):
            failures.append(f"the unaltered copy fails: {check(base)}")
        for what, (rel, change) in alterations.items():
            path = base / rel
            original = path.read_text()
            altered = change(original)
            if altered == original:
                failures.append(f"{what}: the alteration changed nothing ({rel})")
                continue
            path.write_text(altered)
            if not check(base):
                failures.append(f"{what}: not caught")
            path.write_text(original)
    for f in failures:
        print(f, file=sys.stderr)
    print(f"{len(alterations) + 1 - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


def main():
    args = sys.argv[1:]
    if args and args[0] == "--self-test":
        return self_test(args[1] if len(args) > 1 else pathlib.Path(__file__).resolve().parents[2] / "idl")
    idl_dir = args[0] if args else pathlib.Path(__file__).resolve().parents[2] / "idl"
    bad = check(idl_dir)
    for b in bad:
        print(b, file=sys.stderr)
    print("octotrav_msgs matches the IDL" if not bad else f"{len(bad)} differences")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
