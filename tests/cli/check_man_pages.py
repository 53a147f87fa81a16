#!/usr/bin/python3
"""The man pages the build makes with help2man name every option of their program.

Usage: check_man_pages.py MAN1_DIR PROGRAM...
For each program: MAN1_DIR/<program>.1 exists, its title line carries `<program> --version`,
and every --option of the program's help (--help-all where it has one) is in the page.
"""
import os
import re
import subprocess
import sys


def output(*args):
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout


def main():
    man_dir, programs = sys.argv[1], sys.argv[2:]
    for program in programs:
        name = os.path.basename(program)
        page_path = os.path.join(man_dir, name + ".1")
        if not os.path.isfile(page_path):
            sys.exit(f"no man page {page_path}")
        with open(page_path, encoding="utf-8") as f:
            page = f.read().replace("\\-", "-")
        version = output(program, "--version").strip()
        title = next((line for line in page.splitlines() if line.startswith(".TH ")), "")
        if version not in title:
            sys.exit(f"{page_path}: title {title!r} without the version {version}")
        help_text = output(program, "--help")
        if "--help-all" in help_text:
            help_text = output(program, "--help-all")
        options = sorted(set(re.findall(r"--[a-z][a-z0-9-]*", help_text)))
        missing = [o for o in options if o not in page]
        if len(options) < 5 or missing:
            sys.exit(f"{page_path}: of {options} missing {missing}")
        print(f"{name}.1: {len(options)} options, version {version}")


if __name__ == "__main__":
    main()
