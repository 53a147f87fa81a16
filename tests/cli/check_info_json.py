#!/usr/bin/python3
"""`octotrav info --json` is one JSON object with the keys and values of the key: value lines.

Usage: check_info_json.py OCTOTRAV SCAN_FOLDER
Builds a map of the scan folder, reads its info both ways and compares them; then reads a map
whose file name needs escaping in JSON.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile


def run(*args):
    r = subprocess.run(args, capture_output=True, text=True, check=False)
    if r.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {r.returncode}\n{r.stderr}")
    return r.stdout


def key_values(text):
    pairs = []
    for line in text.splitlines():
        key, _, value = line.partition(": ")
        pairs.append((key, value))
    return pairs


def same(text, value):
    """Whether the text form of a key and its JSON value say the same."""
    if isinstance(value, list):
        return [float(v) for v in text.split()] == value
    if isinstance(value, str):
        return text == value
    return float(text) == value


def main():
    octotrav, folder = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        map_path = os.path.join(tmp, "m.ot")
        run(octotrav, "build", "--resolution", "0.2", "--out", map_path, folder)
        out = run(octotrav, "info", "--json", map_path)
        if out.count("\n") != 1:
            sys.exit(f"not one line: {out!r}")
        info = json.loads(out)
        pairs = key_values(run(octotrav, "info", map_path))
        if [k for k, _ in pairs] != list(info):
            sys.exit(f"keys differ: {[k for k, _ in pairs]} against {list(info)}")
        for key, text in pairs:
            if not same(text, info[key]):
                sys.exit(f"{key}: text {text!r}, JSON {info[key]!r}")
        if info["file"] != map_path or info["tree_type"] != "TravOcTree":
            sys.exit(f"file or tree_type: {info}")
        if info["resolution_m"] != 0.2 or info["surface_voxels"] <= 0:
            sys.exit(f"resolution or surface: {info}")
        if len(info["bounds_min_m"]) != 3 or len(info["bounds_max_m"]) != 3:
            sys.exit(f"bounds: {info}")

        odd = os.path.join(tmp, 'a "quoted" \\ name\t.ot')
        shutil.copy(map_path, odd)
        escaped = json.loads(run(octotrav, "info", "--json", odd))
        if escaped["file"] != odd:
            sys.exit(f"file name read back as {escaped['file']!r}, written {odd!r}")
    print(f"info --json: {len(info)} keys, same as the text")


if __name__ == "__main__":
    main()
