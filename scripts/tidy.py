#!/usr/bin/env python3
"""Runs the checked-in .clang-tidy set over every source of core/, app/ and widgets/; any warning fails.

  scripts/tidy.py [--build DIR] [--jobs N] [--per-file] [FILE ...]

DIR is a configured build tree with compile_commands.json (default build-sanitize, the clang 14 tree
of scripts/test). The sources of one target are checked together, as one translation unit that
includes them in turn (at most --batch files each, default 30), so the headers they share are parsed
and matched once instead of once per file (the 26 sources of widgets/ take half as long as one unit
as they do as three; the whole run about 6 minutes of CPU). A source's file-scope `using`
declarations and macros then reach the sources after it in its unit, which could hide or add a
finding there; --per-file checks without that. A batch that does not compile as one unit (two files
defining the same internal name) is checked file by file instead. --per-file checks every file on
its own; FILE arguments restrict the run to those sources. Warnings are printed once each, sorted,
as FILE:LINE:COL: warning: TEXT [check].
"""
import argparse
import concurrent.futures
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHECKED = ("core", "app", "widgets")
TIMES = False
DIAGNOSTIC = re.compile(r"^(/[^:]+):(\d+):(\d+): (warning|error): (.*)$")


def clang_tidy():
    for name in ("clang-tidy-14", "clang-tidy"):
        path = shutil.which(name)
        if path:
            return path
    sys.exit("clang-tidy not found: run scripts/install-deps --test")


def target_of(entry):
    """The CMake target an entry of compile_commands.json builds, from its object path."""
    args = shlex.split(entry["command"]) if "command" in entry else entry["arguments"]
    out = args[args.index("-o") + 1]
    match = re.search(r"CMakeFiles/([^/]+)\.dir/", out)
    return (match.group(1) if match else out), args


def checked_sources(build, only):
    with open(os.path.join(build, "compile_commands.json")) as f:
        entries = json.load(f)
    wanted = {os.path.realpath(p) for p in only}
    groups = {}
    seen = set()
    for entry in entries:
        path = os.path.realpath(os.path.join(entry["directory"], entry["file"]))
        rel = os.path.relpath(path, ROOT)
        if rel.split(os.sep)[0] not in CHECKED or (wanted and path not in wanted) or path in seen:
            continue  # a source built by several targets (one per instruction set) is checked once
        seen.add(path)
        target, args = target_of(entry)
        groups.setdefault(target, []).append((path, args, entry["directory"]))
    return groups


def unit_command(args, source):
    """The compile arguments of a target with SOURCE as the one input and no output file."""
    out = []
    skip = False
    for i, arg in enumerate(args):
        if skip:
            skip = False
            continue
        if arg == "-o":
            skip = True
            continue
        if arg == "-c":
            continue
        if i > 0 and os.path.isabs(arg) and arg.endswith((".cpp", ".cc", ".cxx")):
            continue
        out.append(arg)
    return out + ["-c", source]


def run_unit(tidy, work, name, sources, directory, args):
    """Runs clang-tidy on one unit; returns (diagnostics, compiled)."""
    unit = os.path.join(work, name + ".cpp")
    with open(unit, "w") as f:
        for path in sources:
            f.write('#include "%s"\n' % path)
    database = os.path.join(work, name)
    os.makedirs(database, exist_ok=True)
    with open(os.path.join(database, "compile_commands.json"), "w") as f:
        json.dump([{"directory": directory, "file": unit, "arguments": unit_command(args, unit)}], f)
    started = time.monotonic()
    result = subprocess.run(
        # A GCC tree's flags that clang does not know are no finding.
        [tidy, "-p", database, "--quiet", "--extra-arg=-Wno-unknown-warning-option",
         "--extra-arg=-Wno-unused-command-line-argument", "--config-file=" + os.path.join(ROOT, ".clang-tidy"),
         "--header-filter=^" + re.escape(ROOT) + "/(" + "|".join(CHECKED) + ")/", unit],
        capture_output=True, text=True)
    if TIMES:
        print("%6.1f s  %s (%d sources)" % (time.monotonic() - started, name, len(sources)), file=sys.stderr)
    # Warnings count in the checked sources only (not in the unit file, nor in a library's header);
    # an error anywhere means the unit did not compile, and says where.
    found = []
    errors = []
    for line in (result.stdout + result.stderr).splitlines():
        match = DIAGNOSTIC.match(line)
        if not match:
            continue
        path, row, col, kind, text = match.groups()
        rel = os.path.relpath(path, ROOT)
        if kind == "error":
            errors.append((rel, int(row), int(col), kind, text))
        elif rel.split(os.sep)[0] in CHECKED:
            found.append((rel, int(row), int(col), kind, text))
    if result.returncode != 0 and not errors:
        output = (result.stderr or result.stdout).strip().splitlines()
        errors.append((name, 0, 0, "error", "clang-tidy failed (exit %d): %s" % (result.returncode,
                                                                                 output[-1] if output else "no output")))
    return found, errors


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build-sanitize"))
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--batch", type=int, default=30, help="most sources in one unit")
    parser.add_argument("--per-file", action="store_true", help="one clang-tidy run per source")
    parser.add_argument("--times", action="store_true", help="print each unit's time")
    parser.add_argument("files", nargs="*")
    opts = parser.parse_args()
    global TIMES
    TIMES = opts.times
    if not os.path.exists(os.path.join(opts.build, "compile_commands.json")):
        sys.exit("%s has no compile_commands.json: configure it first (scripts/test builds it)" % opts.build)
    tidy = clang_tidy()
    groups = checked_sources(opts.build, opts.files)
    work = os.path.join(opts.build, "tidy")
    os.makedirs(work, exist_ok=True)
    units = []
    for target, entries in sorted(groups.items()):
        size = 1 if opts.per_file else max(1, opts.batch)
        for start in range(0, len(entries), size):
            chunk = entries[start:start + size]
            units.append(("%s_%d" % (target, start // size), chunk))
    diagnostics = set()
    fallback = []
    checked = 0

    def check(unit):
        name, chunk = unit
        found, errors = run_unit(tidy, work, name, [p for p, _, _ in chunk], chunk[0][2], chunk[0][1])
        if not errors or len(chunk) == 1:
            return found + errors, [], len(chunk)
        # Two sources of the batch clash as one unit: check each on its own; a source that does not
        # compile alone is a finding.
        alone = []
        for i, (path, args, directory) in enumerate(chunk):
            own, own_errors = run_unit(tidy, work, "%s_alone%d" % (name, i), [path], directory, args)
            alone += own + own_errors
        return alone, [name], len(chunk)

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, opts.jobs)) as pool:
        for found, fell, count in pool.map(check, units):
            diagnostics.update(found)
            fallback += fell
            checked += count
    for name in fallback:
        print("note: %s does not compile as one unit; checked file by file" % name, file=sys.stderr)
    for path, row, col, kind, text in sorted(diagnostics):
        print("%s:%d:%d: %s: %s" % (path, row, col, kind, text))
    print("clang-tidy: %d sources in %d units, %d findings" % (checked, len(units), len(diagnostics)),
          file=sys.stderr)
    return 1 if diagnostics else 0


if __name__ == "__main__":
    sys.exit(main())
