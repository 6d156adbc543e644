#!/usr/bin/env python3
"""Runs every command the documentation shows: each ```sh and ```python block of README.md and
docs/*.md, so that a snippet that fails when copied fails a test (ctest: docs.commands_run and
docs.commands_run_SharedData).

A block that cannot run here says so, with its reason, on the line just before its fence:

    <!-- docs: not run: interactive; tests/view runs the viewer under Xvfb -->

A block without a reason is an error, and so is a marker that stands before no block. sh blocks
run one by one under `bash -e -o pipefail` with `glance` on PATH (the build's program); the python
blocks of one file run in order in one interpreter, as a reader types them into one session, with
the build's module on PYTHONPATH. Each runs in a scratch folder that holds the repository's
examples/, tools/ and build/ (as links), ../shared/data where the checkout has it, and the names
the docs use bare (bunny.obj, city.hdr, city.exr, ...) linked to their files in ../shared/data.
Blocks that use ../shared/data (and a file's python session when any of its blocks does) run only
with --shared, and are skipped when it is absent; the others only without it.

usage: run-doc-blocks.py SOURCE_DIR BUILD_DIR [--shared] [--list]
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

MARK = re.compile(r"^<!--\s*docs:\s*not run:\s*(.*?)\s*-->\s*$")
FENCE = re.compile(r"^```(\w*)\s*$")
# The shared files the docs name without their folder, and where they are.
BARE = {
    "bunny.obj": "mesh/bunny.obj", "teapot.obj": "mesh/teapot.obj", "suzanne.obj": "mesh/suzanne.obj",
    "dragon.obj": "mesh/dragon.obj", "city.hdr": "env/city.hdr", "city.exr": "env/city.exr",
    "sunrise.hdr": "env/sunrise.hdr", "studio.hdr": "env/studio.hdr", "interior.hdr": "env/interior.hdr",
}
TIMEOUT_S = 300


def blocks(path):
    """(line, language, text, reason-not-run or None) of each fenced block of a Markdown file."""
    lines = open(path, encoding="utf-8").read().split("\n")
    out, i, reason, reason_line = [], 0, None, 0
    while i < len(lines):
        m = MARK.match(lines[i])
        if m:
            if not m.group(1):
                raise SystemExit(f"{path}:{i + 1}: a 'docs: not run' marker needs its reason")
            reason, reason_line = m.group(1), i + 1
            i += 1
            continue
        f = FENCE.match(lines[i])
        if f:
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            if reason is not None and reason_line != i:
                raise SystemExit(f"{path}:{reason_line}: a 'docs: not run' marker must stand just before its block")
            out.append((i + 1, f.group(1), "\n".join(lines[i + 1:j]), reason))
            reason = None
            i = j + 1
            continue
        if reason is not None and lines[i].strip():
            raise SystemExit(f"{path}:{reason_line}: a 'docs: not run' marker stands before no block")
        i += 1
    return out


def needs_shared(text):
    return "../shared" in text or any(re.search(r"(?<![\w/.-])" + re.escape(name) + r"\b", text) for name in BARE)


def scratch(source, build, shared):
    """A folder to run in: run/ with the repository's folders as links, ../shared beside it."""
    root = tempfile.mkdtemp(prefix="glance-docs-")
    run = os.path.join(root, "run")
    os.mkdir(run)
    for name in ("examples", "tools", "shaders"):
        os.symlink(os.path.join(source, name), os.path.join(run, name))
    os.symlink(build, os.path.join(run, "build"))
    if shared:
        os.symlink(shared, os.path.join(root, "shared"))
        for name, rel in BARE.items():
            if os.path.exists(os.path.join(shared, "data", rel)):
                os.symlink(os.path.join(shared, "data", rel), os.path.join(run, name))
    bin_dir = os.path.join(root, "bin")
    os.mkdir(bin_dir)
    os.symlink(os.path.join(build, "glance"), os.path.join(bin_dir, "glance"))
    return root, run, bin_dir


def main(argv):
    args = [a for a in argv[1:] if a and not a.startswith("--")]  # ctest passes an empty one for no --shared
    if len(args) != 2:
        raise SystemExit(__doc__)
    source, build = (os.path.abspath(a) for a in args)
    want_shared, listing = "--shared" in argv, "--list" in argv
    shared = os.path.abspath(os.path.join(source, "..", "shared"))
    have_shared = os.path.isdir(os.path.join(shared, "data"))
    files = [os.path.join(source, "README.md")] + sorted(
        os.path.join(source, "docs", f) for f in os.listdir(os.path.join(source, "docs")) if f.endswith(".md"))

    ran = failed = skipped = 0
    for path in files:
        rel = os.path.relpath(path, source)
        python_session = []  # the file's python blocks, run together at the end
        found = blocks(path)
        # One session needs ../shared/data when any of its blocks does: later blocks use what
        # earlier ones loaded.
        python_shared = any(needs_shared(t) for _, lang, t, r in found if lang == "python" and r is None)
        for line, lang, text, reason in found:
            if lang not in ("sh", "python"):
                # A command in a block of another kind would be skipped without a word.
                if any(re.match(r"\s*(\$\s*)?((glance|python3?|cmake|ctest)(\s|$)|tools/)", l) for l in text.split("\n")):
                    raise SystemExit(f"{rel}:{line}: a command in a ```{lang} block: tag it sh (or python) so that it runs")
                continue
            where = f"{rel}:{line}"
            if reason is not None:
                print(f"not run  {where}: {reason}")
                continue
            if (python_shared if lang == "python" else needs_shared(text)) != want_shared:
                continue
            if want_shared and not have_shared:
                print(f"skipped  {where}: ../shared/data is absent")
                skipped += 1
                continue
            if lang == "python":
                python_session.append((where, text))
            elif listing:
                print(f"would run {where}")
            else:
                ran += 1
                failed += not run_block(where, ["bash", "-e", "-o", "pipefail", "-c", text], source, build,
                                        shared if have_shared else None)
        if python_session and not listing:
            ran += 1
            text = "\n".join(f"# {w}\n{t}" for w, t in python_session)
            where = ", ".join(w for w, _ in python_session)
            failed += not run_block(where, [sys.executable, "-c", text], source, build, shared if have_shared else None)
    print(f"{ran - failed} passed, {failed} failed, {skipped} skipped")
    return 1 if failed else 0


def run_block(where, command, source, build, shared):
    root, run, bin_dir = scratch(source, build, shared)
    env = dict(os.environ)
    env["PATH"] = bin_dir + os.pathsep + env.get("PATH", "")
    env["PYTHONPATH"] = os.path.join(build, "python")
    env["MPLBACKEND"] = "Agg"
    try:
        r = subprocess.run(command, cwd=run, env=env, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                           timeout=TIMEOUT_S)
        ok = r.returncode == 0
        print(f"{'ok' if ok else 'FAILED':8} {where}")
        if not ok:
            print(f"  exit status {r.returncode}\n  stdout: {r.stdout[-2000:]}\n  stderr: {r.stderr[-4000:]}")
        return ok
    except subprocess.TimeoutExpired:
        print(f"FAILED   {where}: still running after {TIMEOUT_S} s")
        return False
    finally:
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
